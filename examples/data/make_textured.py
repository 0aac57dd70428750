#!/usr/bin/env python3
"""Builds the obj example's textured model (CC0, like everything in this folder).

`python3 examples/data/make_textured.py` writes, next to itself:

- `textured.obj`: a UV sphere (the globe, 64 × 32 segments, radius 1, on the floor) and a
  floor quad, with positions, normals and texture coordinates;
- `textured.mtl`: the globe's material (`map_Kd` colour, `map_Ks` specular map) and the
  floor's (`map_Kd`, `map_Ks`, `map_bump` height map, each tiled with `-s 4 4 1`);
- the five PNG maps, 8-bit, computed here: the globe's oceans and continents (value noise
  with a fixed seed, thresholded), its specular map (oceans shiny, land matte), the floor's
  tiles with grout, their specular map (glazed tiles, matte grout) and their height map
  (tile edges bevelled down to the grout).

Nothing is derived from another model or image. Pure Python (zlib for the PNGs), so the
output is the same on every machine.
"""

import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def png(name, width, height, pixels, channels):
    """Writes 8-bit grey (1) or RGB (3) `pixels` (rows top to bottom) as a PNG."""
    raw = b"".join(b"\x00" + bytes(row) for row in pixels)
    colour = {1: 0, 3: 2}[channels]

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, colour, 0, 0, 0)
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", header))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def lattice(seed, n):
    """A fixed pseudo-random lattice of values in [0, 1) (a linear congruential generator)."""
    state = seed
    out = []
    for _ in range(n * n):
        state = (state * 6364136223846793005 + 1442695040888963407) % (1 << 64)
        out.append((state >> 11) / float(1 << 53))
    return out


def noise(grid, n, u, v):
    """Smooth value noise on an n × n lattice that wraps in u (longitude) and clamps in v."""
    x, y = u * n, v * (n - 1)
    x0, y0 = int(math.floor(x)), min(int(math.floor(y)), n - 2)
    fx, fy = x - x0, y - y0
    sx, sy = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy)
    at = lambda i, j: grid[(j % n) * n + (i % n)]
    top = at(x0, y0) * (1 - sx) + at(x0 + 1, y0) * sx
    bottom = at(x0, y0 + 1) * (1 - sx) + at(x0 + 1, y0 + 1) * sx
    return top * (1 - sy) + bottom * sy


def globe_maps(width=512, height=256):
    octaves = [(lattice(7 + k, 4 << k), 4 << k, 0.5 ** k) for k in range(4)]
    colour, specular = [], []
    for row in range(height):
        v = (row + 0.5) / height
        latitude = (0.5 - v) * math.pi
        crow, srow = [], []
        for col in range(width):
            u = (col + 0.5) / width
            h = sum(w * noise(g, n, u, v) for g, n, w in octaves) / 1.875
            polar = abs(latitude) > 1.25
            if polar:
                c, s = (235, 240, 245), 90
            elif h > 0.53:
                t = min((h - 0.53) / 0.2, 1.0)
                c = (int(70 + 90 * t), int(120 - 10 * t), int(40 + 20 * t))
                s = 12
            else:
                t = h / 0.53
                c = (int(10 + 20 * t), int(40 + 50 * t), int(110 + 70 * t))
                s = 230
            crow.extend(c)
            srow.append(s)
        colour.append(crow)
        specular.append(srow)
    png("globe_kd.png", width, height, colour, 3)
    png("globe_ks.png", width, height, specular, 1)


def tile_maps(size=256, tiles=2, grout=6, bevel=12):
    """One texture repeat: `tiles` × `tiles` tiles, grout lines `grout` texels wide, and tile
    edges that slope down to the grout over `bevel` texels in the height map."""
    cell = size // tiles
    colour, specular, height = [], [], []
    shades = [(200, 190, 170), (150, 60, 45), (150, 60, 45), (200, 190, 170)]
    for row in range(size):
        crow, srow, hrow = [], [], []
        for col in range(size):
            i, j = col % cell, row % cell
            edge = min(i, j, cell - 1 - i, cell - 1 - j) - grout // 2
            tile = (row // cell) * tiles + (col // cell)
            if edge < 0:
                crow.extend((95, 92, 88))
                srow.append(8)
                hrow.append(0)
            else:
                r, g, b = shades[tile % len(shades)]
                crow.extend((r, g, b))
                srow.append(200)
                t = min(edge / bevel, 1.0)
                hrow.append(int(round(255 * (0.3 + 0.7 * t * (2 - t)))))
        colour.append(crow)
        specular.append(srow)
        height.append(hrow)
    png("tiles_kd.png", size, size, colour, 3)
    png("tiles_ks.png", size, size, specular, 1)
    png("tiles_height.png", size, size, height, 1)


def model():
    lines = ["# The obj example's textured model, written by make_textured.py (CC0).",
             "mtllib textured.mtl", "o globe"]
    segments, rings, radius, centre = 64, 32, 1.0, (0.0, 1.0, 0.0)
    for ring in range(rings + 1):
        theta = math.pi * ring / rings  # 0 at the north pole
        for seg in range(segments + 1):
            phi = 2 * math.pi * seg / segments
            n = (math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi))
            p = tuple(c + radius * x for c, x in zip(centre, n))
            lines.append("v %.6f %.6f %.6f" % p)
            lines.append("vn %.6f %.6f %.6f" % n)
            lines.append("vt %.6f %.6f" % (seg / segments, 1 - ring / rings))
    lines.append("usemtl globe")
    index = lambda ring, seg: ring * (segments + 1) + seg + 1
    for ring in range(rings):
        for seg in range(segments):
            a, b = index(ring, seg), index(ring + 1, seg)
            c, d = index(ring + 1, seg + 1), index(ring, seg + 1)
            lines.append("f %d/%d/%d %d/%d/%d %d/%d/%d" % (a, a, a, b, b, b, c, c, c))
            lines.append("f %d/%d/%d %d/%d/%d %d/%d/%d" % (a, a, a, c, c, c, d, d, d))
    base = (rings + 1) * (segments + 1)
    lines.append("o floor")
    half = 4.0
    for x, z, u, v in [(-half, half, 0, 0), (half, half, 1, 0), (half, -half, 1, 1), (-half, -half, 0, 1)]:
        lines.append("v %.6f 0.000000 %.6f" % (x, z))
        lines.append("vn 0.000000 1.000000 0.000000")
        lines.append("vt %d %d" % (u, v))
    lines.append("usemtl tiles")
    q = [base + k for k in range(1, 5)]
    lines.append("f %d/%d/%d %d/%d/%d %d/%d/%d" % (q[0], q[0], q[0], q[1], q[1], q[1], q[2], q[2], q[2]))
    lines.append("f %d/%d/%d %d/%d/%d %d/%d/%d" % (q[0], q[0], q[0], q[2], q[2], q[2], q[3], q[3], q[3]))
    with open(os.path.join(HERE, "textured.obj"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(HERE, "textured.mtl"), "w") as f:
        f.write("""# The obj example's textured materials, written by make_textured.py (CC0).
newmtl globe
Ka 1 1 1
Kd 1 1 1
Ks 0.6 0.6 0.6
Ns 60
illum 2
map_Kd globe_kd.png
map_Ks -imfchan l globe_ks.png

newmtl tiles
Ka 1 1 1
Kd 1 1 1
Ks 0.5 0.5 0.5
Ns 40
illum 2
map_Kd -s 4 4 1 tiles_kd.png
map_Ks -s 4 4 1 tiles_ks.png
map_bump -s 4 4 1 -bm 0.02 tiles_height.png
""")


if __name__ == "__main__":
    globe_maps()
    tile_maps()
    model()
