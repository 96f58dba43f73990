#!/bin/sh
# The X_ITE references of scenes/text.x3d (600x400), made with ../shared/tools/xite:
#   text.png         X_ITE's own fonts for SERIF, SANS and TYPEWRITER (Droid Serif, Ubuntu,
#                    Ubuntu Mono), so it differs from vkx3d's DejaVu in every glyph's shape;
#   text-dejavu.png  the same scene with each FontStyle's family replaced by the URL of the
#                    DejaVu file vkx3d picks for that family and style (X_ITE loads a family
#                    that is a .ttf URL), so only rasterisation and tessellation differ.
# Usage: tests/refs/xite/make_text_refs.sh XITE_DIR   (run from the repository root)
set -eu
xite=${1:?usage: $0 XITE_DIR}
root=$(pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$root/scenes/text.x3d" "$work/text.x3d" <<'PY'
import re, sys
src, dst = sys.argv[1], sys.argv[2]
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
text = re.sub(r"<FontStyle\b[^>]*>", replace, open(src).read())
open(dst, "w").write(text)
PY
cd "$xite"
node render.mjs "$root/scenes/text.x3d" "$root/tests/refs/xite/text.png" --width 600 --height 400 --option StraightenHorizon=false
node render.mjs "$work/text.x3d" "$root/tests/refs/xite/text-dejavu.png" --width 600 --height 400 --option StraightenHorizon=false
