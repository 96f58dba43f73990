#!/bin/sh
# The X_ITE references of scenes/background_faces.x3d, background_faces_turned.x3d and
# texture_background.x3d
# (300x200, PHONG: NAME.png), made with ../shared/tools/xite; their textures are made by
# scenes/textures/make_sky.py.
# Usage: tests/refs/xite/make_background_refs.sh XITE_DIR   (run from the repository root;
# XITE_DIR is a copy of ../shared/tools/xite where `npm ci` has run)
set -eu
xite=${1:?usage: $0 XITE_DIR}
root=$(pwd)
cd "$xite"
for name in background_faces background_faces_turned texture_background; do
  node render.mjs "$root/scenes/$name.x3d" "$root/tests/refs/xite/$name.png" --width 300 --height 200 \
    --option StraightenHorizon=false
done
