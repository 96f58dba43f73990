#!/bin/sh
# The X_ITE references of scenes/text.x3d (600x400), made with ../shared/tools/xite:
#   text.png         X_ITE's own fonts for SERIF, SANS and TYPEWRITER (Droid Serif, Ubuntu,
#                    Ubuntu Mono), so it differs from vkx3d's DejaVu in every glyph's shape;
#   text-dejavu.png  the same scene with each FontStyle's family replaced by the URL of the
#                    DejaVu file vkx3d picks for that family and style (X_ITE loads a family
#                    that is a .ttf URL), so only rasterisation and tessellation differ;
#   inline_proto-dejavu[-flat].png  scenes/inline_proto.x3d (Inline -> ProtoInstance -> Text)
#                    with its inlined file's families replaced the same way, PHONG and FLAT.
# Usage: tests/refs/xite/make_text_refs.sh XITE_DIR   (run from the repository root)
set -eu
xite=${1:?usage: $0 XITE_DIR}
root=$(pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$root/scenes/inline_proto.x3d" "$work/"
python3 - "$root/scenes" "$work" text.x3d inline_proto_inner.x3d <<'PY'
import re, sys
scenes, work, names = sys.argv[1], sys.argv[2], sys.argv[3:]
fonts = {"SERIF": ("DejaVuSerif", "Italic"), "SANS": ("DejaVuSans", "Oblique"),
         "TYPEWRITER": ("DejaVuSansMono", "Oblique")}
def font(family, style):
    base, italic = fonts[family]
    suffix = {"PLAIN": "", "BOLD": "-Bold", "ITALIC": "-" + italic, "BOLDITALIC": "-Bold" + italic}[style]
    return "/fs/usr/share/fonts/truetype/dejavu/%s%s.ttf" % (base, suffix)
def replace(m):
    tag = m.group(0)
    family = re.search(r"family='\"(\w+)\"'", tag).group(1)
    style = re.search(r'style="(\w+)"', tag)
    return re.sub(r"family='\"\w+\"'", "family='\"%s\"'" % font(family, style.group(1) if style else "PLAIN"), tag)
for name in names:
    text = re.sub(r"<FontStyle\b[^>]*>", replace, open(scenes + "/" + name).read())
    open(work + "/" + name, "w").write(text)
PY
cd "$xite"
node render.mjs "$root/scenes/text.x3d" "$root/tests/refs/xite/text.png" --width 600 --height 400 --option StraightenHorizon=false
node render.mjs "$work/text.x3d" "$root/tests/refs/xite/text-dejavu.png" --width 600 --height 400 --option StraightenHorizon=false
for mode in PHONG FLAT; do
  suffix=$([ $mode = FLAT ] && echo -flat || true)
  node render.mjs "$work/inline_proto.x3d" "$root/tests/refs/xite/inline_proto-dejavu$suffix.png" \
    --width 600 --height 400 --option StraightenHorizon=false --shading $mode
done
