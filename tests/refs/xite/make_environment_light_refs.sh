#!/bin/sh
# The X_ITE references of scenes/environment_light.x3d (300x200, PHONG and FLAT:
# environment_light.png, environment_light-flat.png), made with ../shared/tools/xite.
# Usage: tests/refs/xite/make_environment_light_refs.sh XITE_DIR   (run from the repository
# root; XITE_DIR is a copy of ../shared/tools/xite where `npm ci` has run)
set -eu
xite=${1:?usage: $0 XITE_DIR}
root=$(pwd)
cd "$xite"
node render.mjs "$root/scenes/environment_light.x3d" "$root/tests/refs/xite/environment_light.png" \
  --width 300 --height 200 --option StraightenHorizon=false
node render.mjs "$root/scenes/environment_light.x3d" "$root/tests/refs/xite/environment_light-flat.png" \
  --width 300 --height 200 --option StraightenHorizon=false --shading FLAT
