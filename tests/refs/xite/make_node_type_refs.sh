#!/bin/sh
# The X_ITE references (300x200) of scenes/pixel_texture.x3d (PHONG and FLAT:
# pixel_texture.png, pixel_texture-flat.png), scenes/line_properties.x3d (PHONG: its lines are
# unlit, the shading mode does not change them), scenes/clip_plane.x3d (PHONG: X_ITE's FLAT
# leaves the solid FALSE insides the planes open unlit, against the spec), scenes/layers.x3d
# (PHONG and FLAT: layers.png, layers-flat.png) and scenes/point_properties.x3d (PHONG: points
# are unlit, and its Box is the same in FLAT), made with ../shared/tools/xite.
# Usage: tests/refs/xite/make_node_type_refs.sh XITE_DIR   (run from the repository
# root; XITE_DIR is a copy of ../shared/tools/xite where `npm ci` has run)
set -eu
xite=${1:?usage: $0 XITE_DIR}
root=$(pwd)
cd "$xite"
render() {  # SCENE OUT [--shading FLAT]
  scene=$1 out=$2
  shift 2
  node render.mjs "$root/scenes/$scene.x3d" "$root/tests/refs/xite/$out.png" \
    --width 300 --height 200 --option StraightenHorizon=false "$@"
}
render pixel_texture pixel_texture
render pixel_texture pixel_texture-flat --shading FLAT
render line_properties line_properties
render clip_plane clip_plane
render layers layers
render layers layers-flat --shading FLAT
render point_properties point_properties
