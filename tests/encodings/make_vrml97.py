#!/usr/bin/env python3
"""Makes tests/encodings/vrml97/*.wrl from X_ITE's ClassicVRML conversions in
tests/encodings/classic/, for the scenes whose nodes VRML 97 has: the header becomes
'#VRML V2.0 utf8', PROFILE/COMPONENT/META/UNIT go, the access types take VRML 97's names
(exposedField, field, eventIn, eventOut), Switch 'children' / LOD 'children' take VRML 97's
'choice' / 'level', and an Inline of a classic file that has a twin here names the twin.
Scenes with an ImageTexture are left out: VRML 97 replaces diffuseColor by an RGB texture
where X3D 4 multiplies (17.2.2), so they would not render like their original.
usage: tests/encodings/make_vrml97.py   (from the repository root)"""
import pathlib
import re

VRML97_NODES = set("""Anchor Appearance AudioClip Background Billboard Box Collision Color
ColorInterpolator Cone Coordinate CoordinateInterpolator Cylinder CylinderSensor DirectionalLight
ElevationGrid Extrusion Fog FontStyle Group ImageTexture IndexedFaceSet IndexedLineSet Inline LOD
Material MovieTexture NavigationInfo Normal NormalInterpolator OrientationInterpolator PixelTexture
PlaneSensor PointLight PointSet PositionInterpolator ProximitySensor ScalarInterpolator Script
Shape Sound Sphere SphereSensor SpotLight Switch Text TextureCoordinate TextureTransform TimeSensor
TouchSensor Transform Viewpoint VisibilitySensor WorldInfo""".split())
ACCESS = {"inputOutput": "exposedField", "initializeOnly": "field", "inputOnly": "eventIn",
          "outputOnly": "eventOut"}
TOKEN = re.compile(r'"(?:[^"\\]|\\.)*"|#[^\n]*|[{}\[\]]|[^\s{}\[\]",#]+|\s+|,')


def convert(text):
    """The VRML 97 text, or None when a node type is not VRML 97's (or the scene is textured)."""
    out, stack, last_word, protos = [], [], None, set()
    lines = text.split("\n")
    body = "\n".join(l for l in lines[1:] if not re.match(r"\s*(PROFILE|COMPONENT|META|UNIT)\b", l))
    for m in TOKEN.finditer(body):
        t = m.group(0)
        if t == "{":
            stack.append(last_word)
        elif t == "}":
            stack.pop() if stack else None
        elif not t.isspace() and t[0] not in '"#,[]':
            if last_word == "PROTO":
                protos.add(t)
            nxt = body[m.end():].lstrip()
            if nxt.startswith("{") and t[0].isupper() and t not in VRML97_NODES and t not in protos:
                return None
            if t == "ImageTexture" or t in ("IMPORT", "EXPORT"):
                return None
            t = ACCESS.get(t, t)
            if t == "children" and stack and stack[-1] in ("Switch", "LOD"):
                t = "choice" if stack[-1] == "Switch" else "level"
            last_word = t
        out.append(t)
    return "#VRML V2.0 utf8\n" + "".join(out)


def main():
    root = pathlib.Path("tests/encodings")
    for old in (root / "vrml97").glob("*.wrl"):
        old.unlink()
    made = {}
    for path in sorted((root / "classic").glob("*.x3dv")):
        text = convert(path.read_text())
        if text is not None:
            made[path.stem] = text
    for stem, text in made.items():
        # An Inline of a classic file that has a VRML 97 twin names the twin.
        for other in made:
            text = text.replace(f'"{other}.x3dv"', f'"{other}.wrl"')
        (root / "vrml97" / (stem + ".wrl")).write_text(text)
        print("made", stem + ".wrl")


if __name__ == "__main__":
    main()
