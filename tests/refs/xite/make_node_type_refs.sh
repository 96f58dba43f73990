#!/bin/sh
# The X_ITE references (300x200) of scenes/pixel_texture.x3d (PHONG and FLAT:
# pixel_texture.png, pixel_texture-flat.png), scenes/line_properties.x3d (PHONG: its lines are
# unlit, the shading mode does not change them), scenes/clip_plane.x3d (PHONG: X_ITE's FLAT
# leaves the solid FALSE insides the planes open unlit, against the spec), scenes/layers.x3d
# (PHONG and FLAT: layers.png, layers-flat.png) and scenes/point_properties.x3d (PHONG: points
# are unlit, and its Box is the same in FLAT) and scenes/multi_texture.x3d (below), made with
# ../shared/tools/xite.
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
# TwoSidedMaterial, PHONG only (X_ITE's FLAT leaves back faces unlit), the mode named: X_ITE's
# default GOURAUD differs from it.
render two_sided_material two_sided_material --shading PHONG
# scenes/multi_texture.x3d (PHONG and FLAT: multi_texture.png, multi_texture-flat.png), each
# mode named: X_ITE's default is GOURAUD, which for a Material of an X3D 3 file lights per
# vertex and applies a MultiTexture after lighting (an X3D 4 file's, as this one, is lit per
# pixel in every mode). X_ITE 15 draws a MultiTexture shape after another with the other's
# stages, so each of the six shapes is rendered alone (the scene with the other shapes taken
# out) and the six images, black but for their shape, are put together by the brightest pixel.
render_each() {  # OUT [--shading FLAT]
  out=$1
  shift
  tmp=$(mktemp -d)
  ln -s "$root/scenes/textures" "$tmp/textures"
  python3 - "$root/scenes/multi_texture.x3d" "$tmp" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
head, *shapes = text.split("    <Transform translation=")
shapes[-1], tail = shapes[-1].split("  </Scene>")
defs = dict(re.findall(r'DEF="(\w+)" url=(\'[^\']*\')', text))
for i, shape in enumerate(shapes):
    shape = re.sub(r'DEF="\w+" ', "", shape)
    shape = re.sub(r'<ImageTexture USE="(\w+)"/>', lambda m: "<ImageTexture url=%s/>" % defs[m.group(1)], shape)
    open("%s/shape%d.x3d" % (sys.argv[2], i), "w").write(head + "    <Transform translation=" + shape + "  </Scene>" + tail)
PY
  for scene in "$tmp"/shape*.x3d; do
    node render.mjs "$scene" "${scene%.x3d}.png" --width 300 --height 200 \
      --option StraightenHorizon=false "$@"
  done
  python3 -c "import sys
from PIL import Image, ImageChops
images = [Image.open(p).convert('RGB') for p in sys.argv[2:]]
out = images[0]
for image in images[1:]: out = ImageChops.lighter(out, image)
out.save(sys.argv[1])" "$root/tests/refs/xite/$out.png" "$tmp"/shape*.png
  rm -rf "$tmp"
}
render_each multi_texture --shading PHONG
render_each multi_texture-flat --shading FLAT
