#!/usr/bin/env python3
"""The six faces of scenes/background_faces.x3d's panorama, 128x128 each: sky_<face>.png; and
cube_<face>.png for scenes/cube_map.x3d, the same without the grid (whose one-texel lines
measure the reference browser's cube-map filtering more than where the faces go); and for
scenes/image_cube_map.x3d the same six faces in one 4:3 cross, cube_cross.png (top above front;
left, front, right, back in a row; bottom below front; the two corners' cells black), and a 2:1
equirectangular panorama, cube_panorama.png: eight sectors of longitude, each its own colour,
in four bands of latitude, light at the top and dark at the bottom.

Each face has its own colour, a grid every 16 texels, and its initial (F B L R T D) drawn in
a 5x7 bitmap font, upright as a viewer inside the cube sees it, so that a face put in the
wrong place, mirrored or turned shows at once. The top face is RGBA with alpha falling from
1 at its centre to 0.25 at its edges: the sky shows through it. Plain zlib, no imaging library.
Run from the repository root: python3 scenes/textures/make_sky.py
"""
import struct
import zlib

SIZE = 128
GLYPHS = {  # 5x7, top row first
    "F": ["11111", "10000", "10000", "11110", "10000", "10000", "10000"],
    "B": ["11110", "10001", "10001", "11110", "10001", "10001", "11110"],
    "L": ["10000", "10000", "10000", "10000", "10000", "10000", "11111"],
    "R": ["11110", "10001", "10001", "11110", "10100", "10010", "10001"],
    "T": ["11111", "00100", "00100", "00100", "00100", "00100", "00100"],
    "D": ["11110", "10001", "10001", "10001", "10001", "10001", "11110"],
}
FACES = {  # name: (letter, colour)
    "front": ("F", (200, 70, 60)),
    "back": ("B", (60, 90, 200)),
    "left": ("L", (70, 170, 80)),
    "right": ("R", (210, 180, 50)),
    "top": ("T", (150, 200, 230)),
    "bottom": ("D", (120, 90, 60)),
}


def png(path, width, height, rows, channels):
    color_type = 6 if channels == 4 else 2
    raw = b"".join(b"\0" + bytes(row) for row in rows)
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, color_type, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def face_rows(name, grid=True):
    letter, colour = FACES[name]
    glyph = GLYPHS[letter]
    scale = 8  # the glyph is 40x56 texels, centred
    x0, y0 = (SIZE - 5 * scale) // 2, (SIZE - 7 * scale) // 2
    channels = 4 if name == "top" else 3
    rows = []
    for y in range(SIZE):
        row = []
        for x in range(SIZE):
            c = colour
            if grid and (x % 16 == 0 or y % 16 == 0):
                c = tuple(v // 2 for v in colour)
            gx, gy = (x - x0) // scale, (y - y0) // scale
            if 0 <= gx < 5 and 0 <= gy < 7 and glyph[gy][gx] == "1":
                c = (250, 250, 250)
            row += list(c)
            if channels == 4:
                r = max(abs(x - SIZE / 2), abs(y - SIZE / 2)) / (SIZE / 2)
                row.append(int(round(255 * (1.0 - 0.75 * r))))
        rows.append(row)
    return rows, channels


def face(name, grid=True, prefix="sky"):
    rows, channels = face_rows(name, grid)
    png(f"scenes/textures/{prefix}_{name}.png", SIZE, SIZE, rows, channels)


def cross():
    cells = {(1, 0): "top", (0, 1): "left", (1, 1): "front", (2, 1): "right", (3, 1): "back",
             (1, 2): "bottom"}
    rows = [[] for _ in range(3 * SIZE)]
    for cy in range(3):
        for cx in range(4):
            name = cells.get((cx, cy))
            face_texels = None
            if name:
                face_texels, channels = face_rows(name, grid=False)
            for y in range(SIZE):
                if face_texels is None:
                    rows[cy * SIZE + y] += [0, 0, 0, 255] * SIZE
                elif channels == 4:
                    rows[cy * SIZE + y] += face_texels[y]
                else:
                    rgb = face_texels[y]
                    for x in range(SIZE):
                        rows[cy * SIZE + y] += rgb[3 * x:3 * x + 3] + [255]
    png("scenes/textures/cube_cross.png", 4 * SIZE, 3 * SIZE, rows, 4)


SECTORS = [(200, 70, 60), (210, 180, 50), (70, 170, 80), (60, 170, 170),
           (60, 90, 200), (150, 80, 190), (230, 120, 170), (150, 150, 150)]


def panorama(width=256, height=128):
    rows = []
    for y in range(height):
        band = 4 * y // height  # 0 at the top
        shade = (1.15, 0.9, 0.65, 0.4)[band]
        row = []
        for x in range(width):
            colour = SECTORS[8 * x // width]
            row += [min(255, int(v * shade)) for v in colour]
        rows.append(row)
    png("scenes/textures/cube_panorama.png", width, height, rows, 3)


for name in FACES:
    face(name)
    face(name, grid=False, prefix="cube")
cross()
panorama()
