#!/usr/bin/env python3
"""Writes the meshes of exercises/scenes/mesh.json: a torus about z (R = 1, r = 0.35), 48 × 24
quads with vertex normals (smooth, Phong-shaded), and a regular icosahedron of unit
circumradius with no normals (faceted). Run from the repository's top: python3
exercises/scenes/meshes/make_meshes.py. Public domain."""
import math

N, M, R, r = 48, 24, 1.0, 0.35
lines = ["# A torus about z (R = 1, r = 0.35), 48 × 24 quads, with vertex normals.",
         "# Made for luz by exercises/scenes/meshes/make_meshes.py; public domain."]
for i in range(N):
    u = 2 * math.pi * i / N
    for j in range(M):
        v = 2 * math.pi * j / M
        x = (R + r * math.cos(v)) * math.cos(u)
        y = (R + r * math.cos(v)) * math.sin(u)
        z = r * math.sin(v)
        lines.append(f"v {x:.6f} {y:.6f} {z:.6f}")
for i in range(N):
    u = 2 * math.pi * i / N
    for j in range(M):
        v = 2 * math.pi * j / M
        lines.append(f"vn {math.cos(v) * math.cos(u):.6f} {math.cos(v) * math.sin(u):.6f} {math.sin(v):.6f}")
def idx(i, j):
    return (i % N) * M + (j % M) + 1
for i in range(N):
    for j in range(M):
        a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
        lines.append(f"f {a}//{a} {b}//{b} {c}//{c}")
        lines.append(f"f {a}//{a} {c}//{c} {d}//{d}")
open("exercises/scenes/meshes/torus.obj", "w").write("\n".join(lines) + "\n")

t = (1 + 5 ** 0.5) / 2
vs = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
      (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
fs = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
      (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
      (6, 2, 10), (8, 6, 7), (9, 8, 1)]
n = math.sqrt(1 + t * t)
out = ["# A regular icosahedron of unit circumradius, faceted (no normals).",
       "# Made for luz by exercises/scenes/meshes/make_meshes.py; public domain."]
out += [f"v {x / n:.6f} {y / n:.6f} {z / n:.6f}" for x, y, z in vs]
out += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in fs]
open("exercises/scenes/meshes/icosahedron.obj", "w").write("\n".join(out) + "\n")
