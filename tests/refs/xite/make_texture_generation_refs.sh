#!/bin/sh
# The X_ITE references of scenes/texture_generation.x3d (300x200, PHONG and FLAT:
# texture_generation.png, texture_generation-flat.png), scenes/cube_map.x3d,
# scenes/image_cube_map.x3d and scenes/generated_cube_map.x3d (PHONG: cube_map.png,
# image_cube_map.png, generated_cube_map.png), made with ../shared/tools/xite.
# Usage: tests/refs/xite/make_texture_generation_refs.sh XITE_DIR   (run from the repository
# root; XITE_DIR is a copy of ../shared/tools/xite where `npm ci` has run)
set -eu
xite=${1:?usage: $0 XITE_DIR}
root=$(pwd)
cd "$xite"
node render.mjs "$root/scenes/texture_generation.x3d" "$root/tests/refs/xite/texture_generation.png" \
  --width 300 --height 200 --option StraightenHorizon=false
node render.mjs "$root/scenes/texture_generation.x3d" "$root/tests/refs/xite/texture_generation-flat.png" \
  --width 300 --height 200 --option StraightenHorizon=false --shading FLAT
node render.mjs "$root/scenes/cube_map.x3d" "$root/tests/refs/xite/cube_map.png" \
  --width 300 --height 200 --option StraightenHorizon=false
node render.mjs "$root/scenes/image_cube_map.x3d" "$root/tests/refs/xite/image_cube_map.png" \
  --width 300 --height 200 --option StraightenHorizon=false
node render.mjs "$root/scenes/generated_cube_map.x3d" "$root/tests/refs/xite/generated_cube_map.png" \
  --width 300 --height 200 --option StraightenHorizon=false
