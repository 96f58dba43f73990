#!/bin/sh
# The X_ITE references of scenes/shadows.x3d and scenes/shadows_point.x3d (300x200, PHONG and
# FLAT: NAME.png and NAME-flat.png), made with ../shared/tools/xite.
# Usage: tests/refs/xite/make_shadow_refs.sh XITE_DIR   (run from the repository root;
# XITE_DIR is a copy of ../shared/tools/xite where `npm ci` has run)
set -eu
xite=${1:?usage: $0 XITE_DIR}
root=$(pwd)
cd "$xite"
for name in shadows shadows_point; do
  node render.mjs "$root/scenes/$name.x3d" "$root/tests/refs/xite/$name.png" --width 300 --height 200 \
    --option StraightenHorizon=false
  node render.mjs "$root/scenes/$name.x3d" "$root/tests/refs/xite/$name-flat.png" --width 300 --height 200 \
    --option StraightenHorizon=false --shading FLAT
done
