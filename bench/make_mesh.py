#!/usr/bin/env python3
"""Generated benchmark scenes, each with its twin for the floor (../shared/tools/floor).

  make_mesh.py grid TRIANGLES OUT.x3d OUT.raw [OUT.x3dv [OUT.glb]]
      A wavy grid of about TRIANGLES triangles as one IndexedFaceSet (faceted: creaseAngle 0),
      and the same triangles as the floor's --obj-raw file (float32 xyz, 9 per triangle), so
      both programs are given the same mesh; the scene's OrthoViewpoint frames it as the floor
      does, so both also cover the same pixels. OUT.x3dv: the same scene in ClassicVRML, the
      same numbers in the same text (bench/encodings.py reads both). OUT.glb: the same mesh as
      binary glTF (the points as float32, indices as uint32, no normals: flat, as creaseAngle
      0 is), with an orthographic camera where the OrthoViewpoint is.
  make_mesh.py uses COUNT USES.x3d ONE_MESH.x3d ONE_MESH.raw
      COUNT Transforms in a grid, each USE-ing one DEF'd Box; and one IndexedFaceSet holding
      the same triangles (12 per box, at the same places), plus its raw twin.

Standard library only; the grid is written row by row so 4M triangles stay within memory.
"""
import math
import struct
import sys

HEADER = """<?xml version="1.0" encoding="UTF-8"?>
<X3D profile="Interchange" version="3.3"><Scene>
"""


def floor_view(lo, hi):
    """An OrthoViewpoint that frames the box [lo, hi] as the floor frames its --obj-raw mesh:
    the box's half diagonal r fills 0.9 of the half height of the view, about the box's centre
    (floor.cpp: model scale 0.9 / r, glm::ortho of height 2). Both programs then cover the same
    pixels with the same triangles; vkx3d widens the square box to the picture's aspect, as the
    floor's projection does."""
    centre = [(a + b) / 2 for a, b in zip(lo, hi)]
    r = max(math.dist(lo, hi) / 2, 1e-20)
    s = r / 0.9
    return ('<OrthoViewpoint position="%.6f %.6f %.6f" fieldOfView="%.6f %.6f %.6f %.6f"/>\n'
            % (centre[0], centre[1], centre[2] + 3 * r, -s, -s, s, s))
FOOTER = "</Scene></X3D>\n"


def grid_size(triangles):
    # nx by ny quads, two triangles each, 3:2 like the pictures.
    quads = max(1, triangles // 2)
    ny = max(1, round(math.sqrt(quads * 2 / 3)))
    nx = max(1, round(quads / ny))
    return nx, ny


def grid_point(i, j, nx, ny):
    x = -6.0 + 12.0 * i / nx
    y = -4.0 + 8.0 * j / ny
    z = 0.3 * math.sin(3 * x) * math.cos(2 * y)
    return x, y, z


def grid_bounds(nx, ny):
    # z = 0.3 sin(3x) cos(2y) is a product of a function of i and one of j: its extremes over
    # the grid are among the products of their extremes.
    sx = [math.sin(3 * grid_point(i, 0, nx, ny)[0]) for i in range(nx + 1)]
    cy = [math.cos(2 * grid_point(0, j, nx, ny)[1]) for j in range(ny + 1)]
    z = [0.3 * a * b for a in (min(sx), max(sx)) for b in (min(cy), max(cy))]
    return (-6.0, -4.0, min(z)), (6.0, 4.0, max(z))


def grid_index_rows(nx, ny):
    """The grid's coordIndex, a line per row of quads (two triangles each)."""
    for j in range(ny):
        row = []
        for i in range(nx):
            a = j * (nx + 1) + i
            b, c, d = a + 1, a + nx + 2, a + nx + 1
            row.append(f"{a} {b} {c} -1 {a} {c} {d} -1")
        yield " ".join(row) + "\n"


def grid_point_rows(nx, ny):
    """The grid's points, a line per row."""
    for j in range(ny + 1):
        yield ", ".join("%.5f %.5f %.5f" % grid_point(i, j, nx, ny) for i in range(nx + 1)) + "\n"


def grid_classic(triangles, path):
    nx, ny = grid_size(triangles)
    lo, hi = grid_bounds(nx, ny)
    view = floor_view(lo, hi)  # the XML element's numbers, in classic syntax
    position = view.split('position="')[1].split('"')[0]
    fov = view.split('fieldOfView="')[1].split('"')[0]
    with open(path, "w") as out:
        out.write("#X3D V3.3 utf8\nPROFILE Interchange\n")
        out.write(f"OrthoViewpoint {{ position {position} fieldOfView [ {fov} ] }}\n")
        out.write("Shape { appearance Appearance { material Material { diffuseColor 0.8 0.6 0.3 } }\n")
        out.write("geometry IndexedFaceSet { coordIndex [\n")
        out.writelines(grid_index_rows(nx, ny))
        out.write("]\ncoord Coordinate { point [\n")
        out.writelines(grid_point_rows(nx, ny))
        out.write("] } } }\n")


def grid_glb(triangles, path):
    import json
    nx, ny = grid_size(triangles)
    lo, hi = grid_bounds(nx, ny)
    view = floor_view(lo, hi)
    position = [float(v) for v in view.split('position="')[1].split('"')[0].split()]
    fov = [float(v) for v in view.split('fieldOfView="')[1].split('"')[0].split()]
    # The XML's numbers (%.5f), so that both files hold the same points.
    points = [float("%.5f" % c) for j in range(ny + 1) for i in range(nx + 1) for c in grid_point(i, j, nx, ny)]
    index = []
    for j in range(ny):
        for i in range(nx):
            a = j * (nx + 1) + i
            index += [a, a + 1, a + nx + 2, a, a + nx + 2, a + nx + 1]
    binary = struct.pack("<%df" % len(points), *points) + struct.pack("<%dI" % len(index), *index)
    gltf = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"mesh": 0}, {"camera": 0, "translation": position}],
        "cameras": [{"type": "orthographic",
                     "orthographic": {"xmag": fov[2], "ymag": fov[3], "znear": 0.01, "zfar": 1000}}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.6, 0.3, 1], "metallicFactor": 0}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [{"buffer": 0, "byteLength": len(points) * 4},
                        {"buffer": 0, "byteOffset": len(points) * 4, "byteLength": len(index) * 4}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(points) // 3, "type": "VEC3",
             "min": [min(points[k::3]) for k in range(3)], "max": [max(points[k::3]) for k in range(3)]},
            {"bufferView": 1, "componentType": 5125, "count": len(index), "type": "SCALAR"}],
    }
    text = json.dumps(gltf).encode()
    text += b" " * (-len(text) % 4)
    with open(path, "wb") as out:
        out.write(struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + 8 + len(binary)))
        out.write(struct.pack("<I4s", len(text), b"JSON") + text)
        out.write(struct.pack("<I4s", len(binary), b"BIN\0") + binary)


def grid(triangles, x3d_path, raw_path):
    nx, ny = grid_size(triangles)
    with open(x3d_path, "w") as out:
        out.write(HEADER)
        out.write(floor_view(*grid_bounds(nx, ny)))
        out.write('<Shape><Appearance><Material diffuseColor="0.8 0.6 0.3"/></Appearance>\n')
        out.write('<IndexedFaceSet coordIndex="')
        out.writelines(grid_index_rows(nx, ny))
        out.write('">\n<Coordinate point="')
        out.writelines(grid_point_rows(nx, ny))
        out.write('"/></IndexedFaceSet></Shape>\n')
        out.write(FOOTER)
    with open(raw_path, "wb") as raw:
        for j in range(ny):
            p = [grid_point(i, j, nx, ny) for i in range(nx + 1)]
            q = [grid_point(i, j + 1, nx, ny) for i in range(nx + 1)]
            floats = []
            for i in range(nx):
                floats += [*p[i], *p[i + 1], *q[i + 1], *p[i], *q[i + 1], *q[i]]
            raw.write(struct.pack("<%df" % len(floats), *floats))
    return 2 * nx * ny


# A Box of size s: 6 faces, 2 triangles each, counter-clockwise seen from outside.
BOX_FACES = [  # (axis, sign)
    (0, 1), (0, -1), (1, 1), (1, -1), (2, 1), (2, -1)]


def box_triangles(cx, cy, cz, h):
    tris = []
    for axis, sign in BOX_FACES:
        u, v = [a for a in range(3) if a != axis]
        if sign < 0:
            u, v = v, u
        corners = []
        for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            p = [cx, cy, cz]
            p[axis] += sign * h
            p[u] += du * h
            p[v] += dv * h
            corners.append(tuple(p))
        tris.append((corners[0], corners[1], corners[2]))
        tris.append((corners[0], corners[2], corners[3]))
    return tris


def uses(count, uses_path, mesh_path, raw_path):
    cols = max(1, round(math.sqrt(count * 1.5)))
    rows = math.ceil(count / cols)
    step = min(12.0 / cols, 8.0 / rows)
    size = step * 0.6
    places = []
    for k in range(count):
        i, j = k % cols, k // cols
        places.append((-6.0 + step * (i + 0.5), -4.0 + step * (j + 0.5), 0.0))
    h = size / 2
    lo = (min(p[0] for p in places) - h, min(p[1] for p in places) - h, -h)
    hi = (max(p[0] for p in places) + h, max(p[1] for p in places) + h, h)
    view = floor_view(lo, hi)
    with open(uses_path, "w") as out:
        out.write(HEADER)
        out.write(view)
        first = True
        for x, y, z in places:
            out.write(f'<Transform translation="{x:.5f} {y:.5f} {z:.5f}">')
            if first:
                out.write(f'<Shape DEF="B"><Appearance><Material diffuseColor="0.3 0.6 0.9"/></Appearance>'
                          f'<Box size="{size:.5f} {size:.5f} {size:.5f}"/></Shape>')
                first = False
            else:
                out.write('<Shape USE="B"/>')
            out.write("</Transform>\n")
        out.write(FOOTER)
    triangles = [t for (x, y, z) in places for t in box_triangles(x, y, z, size / 2)]
    with open(mesh_path, "w") as out:
        out.write(HEADER)
        out.write(view)
        out.write('<Shape><Appearance><Material diffuseColor="0.3 0.6 0.9"/></Appearance>\n')
        out.write('<IndexedFaceSet coordIndex="')
        out.write(" ".join(f"{3 * n} {3 * n + 1} {3 * n + 2} -1" for n in range(len(triangles))))
        out.write('">\n<Coordinate point="')
        out.write(", ".join("%.5f %.5f %.5f" % p for t in triangles for p in t))
        out.write('"/></IndexedFaceSet></Shape>\n')
        out.write(FOOTER)
    with open(raw_path, "wb") as raw:
        for t in triangles:
            raw.write(struct.pack("<9f", *t[0], *t[1], *t[2]))
    return len(triangles)


def main(argv):
    if len(argv) in (5, 6, 7) and argv[1] == "grid":
        n = grid(int(argv[2]), argv[3], argv[4])
        if len(argv) >= 6:
            grid_classic(int(argv[2]), argv[5])
        if len(argv) == 7:
            grid_glb(int(argv[2]), argv[6])
    elif len(argv) == 6 and argv[1] == "uses":
        n = uses(int(argv[2]), argv[3], argv[4], argv[5])
    else:
        sys.stderr.write(__doc__)
        return 1
    print(f"{n} triangles")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
