#!/usr/bin/env python3
"""The project's own small glTF 2.0 files, one per group of mapping rules of the glTF front end
(README, "glTF"), written here so that nothing in tests/gltf comes from elsewhere:

  hierarchy.gltf          node TRS and a matrix, children, one mesh used by two nodes, an
                          orthographic camera
  primitive_modes.gltf    TRIANGLES indexed and not, TRIANGLE_STRIP, TRIANGLE_FAN, LINES,
                          LINE_LOOP, LINE_STRIP and POINTS, each with a material; flat normals
                          where NORMAL is missing
  materials.gltf          baseColor, metallic and roughness, emissive with
                          KHR_materials_emissive_strength, KHR_materials_unlit, alphaMode BLEND
                          and MASK, doubleSided, COLOR_0
  textures.gltf           a texture made here (PNG in a data: uri), LINEAR samplers with and
                          without mipmaps, CLAMP_TO_EDGE and MIRRORED_REPEAT,
                          KHR_texture_transform
  lights.gltf             KHR_lights_punctual: directional, point (range) and spot lights

Each has a perspective or orthographic camera, so that X_ITE and vkx3d both see it from there
when the file is opened by itself (tests/refs/xite/make_gltf_refs.sh makes X_ITE's pictures).
Standard library only. Run: python3 tests/gltf/make_gltf.py tests/gltf
"""
import base64
import json
import math
import struct
import sys
import zlib
from pathlib import Path

FLOAT, UINT16, UINT32, UINT8 = 5126, 5123, 5125, 5121


class Gltf:
    def __init__(self):
        self.data = bytearray()
        self.doc = {"asset": {"version": "2.0", "generator": "vkx3d tests/gltf/make_gltf.py"},
                    "scene": 0, "scenes": [{"nodes": []}], "nodes": [], "meshes": [], "materials": [],
                    "accessors": [], "bufferViews": [], "buffers": []}

    def accessor(self, values, kind, component=FLOAT, normalized=False):
        width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[kind]
        fmt = {FLOAT: "f", UINT16: "H", UINT32: "I", UINT8: "B"}[component]
        while len(self.data) % 4:
            self.data.append(0)
        offset = len(self.data)
        self.data += struct.pack("<%d%s" % (len(values), fmt), *values)
        self.doc["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": len(self.data) - offset})
        a = {"bufferView": len(self.doc["bufferViews"]) - 1, "componentType": component,
             "count": len(values) // width, "type": kind}
        if normalized:
            a["normalized"] = True
        if kind == "VEC3" and component == FLOAT:  # POSITION needs min and max
            a["min"] = [min(values[k::3]) for k in range(3)]
            a["max"] = [max(values[k::3]) for k in range(3)]
        self.doc["accessors"].append(a)
        return len(self.doc["accessors"]) - 1

    def material(self, **m):
        self.doc["materials"].append(m)
        return len(self.doc["materials"]) - 1

    def mesh(self, *primitives):
        self.doc["meshes"].append({"primitives": list(primitives)})
        return len(self.doc["meshes"]) - 1

    def node(self, root=True, **n):
        self.doc["nodes"].append(n)
        index = len(self.doc["nodes"]) - 1
        if root:
            self.doc["scenes"][0]["nodes"].append(index)
        return index

    def camera(self, position, **camera):
        self.doc.setdefault("cameras", []).append(camera)
        return self.node(camera=len(self.doc["cameras"]) - 1, translation=position)

    def write(self, path):
        self.doc["buffers"] = [{"byteLength": len(self.data), "uri": "data:application/octet-stream;base64,"
                                + base64.b64encode(bytes(self.data)).decode()}]
        Path(path).write_text(json.dumps(self.doc, indent=1) + "\n")


def quad(g, x, y, size, normal=True, uv=False):
    """A square of `size` at (x, y) in z = 0, facing +Z: POSITION (NORMAL, TEXCOORD_0), indices."""
    h = size / 2
    p = [x - h, y - h, 0, x + h, y - h, 0, x + h, y + h, 0, x - h, y + h, 0]
    attributes = {"POSITION": g.accessor(p, "VEC3")}
    if normal:
        attributes["NORMAL"] = g.accessor([0, 0, 1] * 4, "VEC3")
    if uv:  # glTF's v runs down the image
        attributes["TEXCOORD_0"] = g.accessor([0, 1, 1, 1, 1, 0, 0, 0], "VEC2")
    return attributes, g.accessor([0, 1, 2, 0, 2, 3], "SCALAR", UINT16)


def box(g, size):
    """A cube with per-face normals, 24 vertices."""
    h = size / 2
    positions, normals, index = [], [], []
    for axis in range(3):
        for sign in (1, -1):
            u, v = [a for a in range(3) if a != axis]
            if sign < 0:
                u, v = v, u
            base = len(positions) // 3
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = [0.0, 0.0, 0.0]
                p[axis], p[u], p[v] = sign * h, du * h, dv * h
                positions += p
                n = [0, 0, 0]
                n[axis] = sign
                normals += n
            index += [base, base + 1, base + 2, base, base + 2, base + 3]
    return ({"POSITION": g.accessor(positions, "VEC3"), "NORMAL": g.accessor(normals, "VEC3")},
            g.accessor(index, "SCALAR", UINT16))


def quaternion(axis, angle):
    s = math.sin(angle / 2)
    n = math.sqrt(sum(a * a for a in axis))
    return [axis[0] / n * s, axis[1] / n * s, axis[2] / n * s, math.cos(angle / 2)]


def hierarchy(path):
    g = Gltf()
    red = g.material(pbrMetallicRoughness={"baseColorFactor": [0.8, 0.2, 0.2, 1], "metallicFactor": 0,
                                           "roughnessFactor": 0.6})
    attributes, index = box(g, 1)
    cube = g.mesh({"attributes": attributes, "indices": index, "material": red})
    # TRS, nested: a parent turned and lifted, its child moved and scaled.
    child = g.node(root=False, mesh=cube, translation=[1.6, 0, 0], scale=[0.5, 1, 0.5])
    g.node(mesh=cube, name="parent node", translation=[-1.2, 0.3, 0], rotation=quaternion([0, 1, 0], 0.6),
           children=[child])
    # The same mesh again through a column-major matrix: rotated about X, scaled 0.7, moved.
    c, s = math.cos(0.8), math.sin(0.8)
    m = [0.7, 0, 0, 0, 0, 0.7 * c, 0.7 * s, 0, 0, -0.7 * s, 0.7 * c, 0, 1.2, -0.9, 0.2, 1]
    g.node(mesh=cube, matrix=m)
    g.camera([0.2, 0, 6], type="orthographic", orthographic={"xmag": 3, "ymag": 2.25, "znear": 0.1, "zfar": 50})
    g.write(path)


def primitive_modes(path):
    g = Gltf()
    blue = g.material(pbrMetallicRoughness={"baseColorFactor": [0.3, 0.5, 0.9, 1], "metallicFactor": 0})
    prims = []
    # Row 1: TRIANGLES indexed, not indexed (no NORMAL: flat), TRIANGLE_STRIP, TRIANGLE_FAN.
    attributes, index = quad(g, -2.25, 0.9, 1.2)
    prims.append({"attributes": attributes, "indices": index, "material": blue})
    p = [-1.35, 0.3, 0, -0.15, 0.3, 0, -0.75, 1.5, 0.4]
    prims.append({"attributes": {"POSITION": g.accessor(p, "VEC3")}, "material": blue})
    p = [0.15, 0.3, 0, 1.35, 0.3, 0, 0.15, 1.5, 0, 1.35, 1.5, 0.3]
    prims.append({"attributes": {"POSITION": g.accessor(p, "VEC3")}, "mode": 5, "material": blue})
    p = [2.25, 0.9, 0.3] + [v for k in range(6) for v in (2.25 + 0.6 * math.cos(k * 0.9), 0.9 + 0.6 * math.sin(k * 0.9), 0)]
    prims.append({"attributes": {"POSITION": g.accessor(p, "VEC3")}, "mode": 6, "material": blue})
    # Row 2: LINES, LINE_LOOP, LINE_STRIP (indexed), POINTS.
    ring = lambda cx, n: [v for k in range(n) for v in (cx + 0.5 * math.cos(k * 2 * math.pi / n), -0.9 + 0.5 * math.sin(k * 2 * math.pi / n), 0)]
    prims.append({"attributes": {"POSITION": g.accessor(ring(-2.25, 6), "VEC3")}, "mode": 1, "material": blue})
    prims.append({"attributes": {"POSITION": g.accessor(ring(-0.75, 5), "VEC3")}, "mode": 2, "material": blue})
    prims.append({"attributes": {"POSITION": g.accessor(ring(0.75, 7), "VEC3")},
                  "indices": g.accessor([0, 2, 4, 6, 1, 3, 5], "SCALAR", UINT16), "mode": 3, "material": blue})
    prims.append({"attributes": {"POSITION": g.accessor(ring(2.25, 8), "VEC3")}, "mode": 0, "material": blue})
    g.node(mesh=g.mesh(*prims))
    g.camera([0, 0, 7], type="perspective", perspective={"yfov": 0.7, "znear": 0.1, "zfar": 100})
    g.write(path)


def materials(path):
    g = Gltf()
    prims = []
    def add(x, y, material, colors=None, double=False):
        attributes, index = quad(g, x, y, 1.1)
        if colors:
            attributes["COLOR_0"] = g.accessor(colors, "VEC4", UINT8, normalized=True)
        prim = {"attributes": attributes, "indices": index}
        if material is not None:
            prim["material"] = material
        prims.append(prim)
    add(-1.95, 0.7, g.material(pbrMetallicRoughness={"baseColorFactor": [0.9, 0.6, 0.2, 1], "metallicFactor": 0.3, "roughnessFactor": 0.4}))
    add(-0.65, 0.7, g.material(pbrMetallicRoughness={"baseColorFactor": [0.2, 0.2, 0.2, 1], "metallicFactor": 0},
                               emissiveFactor=[0.4, 0.1, 0.5], extensions={"KHR_materials_emissive_strength": {"emissiveStrength": 2}}))
    add(0.65, 0.7, g.material(pbrMetallicRoughness={"baseColorFactor": [0.2, 0.8, 0.4, 1]}, extensions={"KHR_materials_unlit": {}}))
    # (glTF's default material, metallic 1, is where X_ITE differs: see gltf_conformance_test.)
    add(-1.95, -0.7, g.material(pbrMetallicRoughness={"baseColorFactor": [0.9, 0.9, 0.9, 0.4], "metallicFactor": 0}, alphaMode="BLEND"))
    add(-0.65, -0.7, g.material(pbrMetallicRoughness={"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0}, alphaMode="MASK", alphaCutoff=0.5),
        colors=[255, 0, 0, 255, 0, 255, 0, 100, 0, 0, 255, 255, 255, 255, 0, 200])
    add(0.65, -0.7, g.material(pbrMetallicRoughness={"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0}),
        colors=[255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255])
    back = g.material(pbrMetallicRoughness={"baseColorFactor": [0.6, 0.6, 0.9, 1], "metallicFactor": 0}, doubleSided=True)
    attributes, _ = quad(g, 1.95, -0.7, 1.1)
    prims.append({"attributes": attributes, "indices": g.accessor([0, 2, 1, 0, 3, 2], "SCALAR", UINT16), "material": back})
    g.doc["extensionsUsed"] = ["KHR_materials_emissive_strength", "KHR_materials_unlit"]
    g.node(mesh=g.mesh(*prims))
    g.camera([0, 0, 6], type="perspective", perspective={"yfov": 0.6, "znear": 0.1, "zfar": 100})
    g.write(path)


def png(width, height, pixel):
    """An RGB PNG, pixel(x, y) -> (r, g, b)."""
    rows = b"".join(b"\0" + bytes(c for x in range(width) for c in pixel(x, y)) for y in range(height))
    chunk = lambda kind, data: struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


def textures(path):
    g = Gltf()
    # 8x8: a red and white checker with a blue top-left quadrant (which way up it is shows).
    def pixel(x, y):
        if x < 4 and y < 4:
            return (40, 60, 220)
        return (220, 40, 40) if (x + y) % 2 else (240, 240, 240)
    image = "data:image/png;base64," + base64.b64encode(png(8, 8, pixel)).decode()
    g.doc["images"] = [{"uri": image}]
    # (NEAREST is left out of the picture: X_ITE 15 draws it as LINEAR, which is where it
    # departs from glTF; tests/gltf_test.cpp checks that vkx3d's sampler is NEAREST.)
    g.doc["samplers"] = [{"magFilter": 9729, "minFilter": 9729, "wrapS": 33071, "wrapT": 33071},
                         {"magFilter": 9729, "minFilter": 9987, "wrapS": 33648, "wrapT": 10497}]
    g.doc["textures"] = [{"source": 0, "sampler": 0}, {"source": 0, "sampler": 1}]
    prims = []
    def add(x, y, texture, transform=None):
        attributes, index = quad(g, x, y, 1.3, uv=True)
        info = {"index": texture}
        if transform:
            info["extensions"] = {"KHR_texture_transform": transform}
        m = g.material(pbrMetallicRoughness={"baseColorTexture": info, "metallicFactor": 0}, extensions={"KHR_materials_unlit": {}})
        prims.append({"attributes": attributes, "indices": index, "material": m})
    add(-1.5, 0.75, 0)                                                       # as it is
    add(0.0, 0.75, 0, {"offset": [0.25, 0.0], "scale": [1.5, 1.5]})          # clamped past the edge
    add(1.5, 0.75, 1, {"scale": [2, 2]})                                     # MIRRORED_REPEAT x REPEAT
    add(-1.5, -0.75, 1, {"rotation": 0.5})
    add(0.0, -0.75, 1, {"offset": [0.5, 0.25], "rotation": -0.8, "scale": [0.75, 0.75]})
    add(1.5, -0.75, 1, {"offset": [-0.5, 0.0], "scale": [3, 1]})
    g.doc["extensionsUsed"] = ["KHR_texture_transform", "KHR_materials_unlit"]
    g.node(mesh=g.mesh(*prims))
    g.camera([0, 0, 5], type="perspective", perspective={"yfov": 0.7, "znear": 0.1, "zfar": 100})
    g.write(path)


def lights(path):
    g = Gltf()
    grey = g.material(pbrMetallicRoughness={"baseColorFactor": [0.8, 0.8, 0.8, 1], "metallicFactor": 0, "roughnessFactor": 0.7})
    attributes, index = quad(g, 0, 0, 1)
    floor = g.mesh({"attributes": attributes, "indices": index, "material": grey})
    g.node(mesh=floor, scale=[6, 4, 1])
    attributes, index = box(g, 0.8)
    cube = g.mesh({"attributes": attributes, "indices": index, "material": grey})
    g.node(mesh=cube, translation=[-1.5, 0, 0.4], rotation=quaternion([1, 1, 0], 0.5))
    g.node(mesh=cube, translation=[1.5, 0, 0.4], rotation=quaternion([0, 1, 1], 0.7))
    g.doc["extensionsUsed"] = ["KHR_lights_punctual"]
    g.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"type": "directional", "color": [0.3, 0.3, 0.5], "intensity": 0.8},
        {"type": "point", "color": [1.0, 0.6, 0.3], "intensity": 3, "range": 6},
        {"type": "spot", "color": [0.4, 1.0, 0.5], "intensity": 6, "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.45}}]}}
    def light(index, **placement):
        g.node(extensions={"KHR_lights_punctual": {"light": index}}, **placement)
    light(0, rotation=quaternion([1, 0.3, 0], -0.6))
    light(1, translation=[-1.2, 1.0, 1.6])
    light(2, translation=[1.5, 0.0, 3.0])
    g.camera([0, -2.2, 5.5], type="perspective", perspective={"yfov": 0.75, "znear": 0.1, "zfar": 100})
    g.doc["nodes"][-1]["rotation"] = quaternion([1, 0, 0], 0.38)
    g.write(path)


def main(argv):
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 1
    out = Path(argv[1])
    out.mkdir(parents=True, exist_ok=True)
    for name, make in (("hierarchy", hierarchy), ("primitive_modes", primitive_modes), ("materials", materials),
                       ("textures", textures), ("lights", lights)):
        make(out / (name + ".gltf"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
