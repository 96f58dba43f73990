#!/bin/sh
# The X_ITE references of scenes/oit.x3d with its OrderIndependentTransparency option (300x200,
# PHONG and FLAT: oit.png, oit-flat.png), made with ../shared/tools/xite.
# Usage: tests/refs/xite/make_oit_refs.sh XITE_DIR   (run from the repository root; XITE_DIR is
# a copy of ../shared/tools/xite where `npm ci` has run)
set -eu
xite=${1:?usage: $0 XITE_DIR}
root=$(pwd)
cd "$xite"
node render.mjs "$root/scenes/oit.x3d" "$root/tests/refs/xite/oit.png" \
  --width 300 --height 200 --option StraightenHorizon=false --option OrderIndependentTransparency=true
node render.mjs "$root/scenes/oit.x3d" "$root/tests/refs/xite/oit-flat.png" \
  --width 300 --height 200 --option StraightenHorizon=false --option OrderIndependentTransparency=true \
  --shading FLAT
