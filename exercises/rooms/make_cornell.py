"""Writes cornell-box.json from the published Cornell box data (shared/reference/cornell-box.md).

Units mm, y up. Approximations, stated here and in the file's name field:
- reflectances are RGB band averages of the measured spectra ("R" 600-700 nm, "G" 500-600 nm,
  "B" 400-500 nm; the reference's own derivation, not official values);
- the light's emission is McGuire's RGB (17, 12, 4), in arbitrary units;
- the left (red) wall is non-planar in the data (its 4th corner is 3.2 mm off the plane of the
  other three): that corner is projected onto the plane;
- the light is coplanar with the ceiling: the ceiling is cut into four quads around it.
Each quad's corner order is fixed so that its normal, (c - a) x (d - b), points into the room
(for walls) or out of the block (for the blocks).
Run: python3 exercises/rooms/make_cornell.py (no dependencies).
"""
import json


def sub(a, b): return [a[i] - b[i] for i in range(3)]
def dot(a, b): return sum(a[i] * b[i] for i in range(3))
def cross(a, b): return [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]]


def normal(c):
    return cross(sub(c[2], c[0]), sub(c[3], c[1]))


def oriented(c, toward):
    """The corners, reversed if needed so that the normal points toward `toward`."""
    centre = [sum(p[i] for p in c) / 4 for i in range(3)]
    return c if dot(normal(c), sub(toward, centre)) > 0 else c[::-1]


def away(c, centre_of_block):
    centre = [sum(p[i] for p in c) / 4 for i in range(3)]
    return c if dot(normal(c), sub(centre, centre_of_block)) > 0 else c[::-1]


W, G, R = [0.734, 0.736, 0.698], [0.133, 0.351, 0.114], [0.576, 0.083, 0.056]
room_centre = [278, 274.4, 279.6]
y = 548.8
walls = [
    ("floor (white)", [[552.8, 0, 0], [0, 0, 0], [0, 0, 559.2], [549.6, 0, 559.2]], W, None),
    ("ceiling front (white)", [[556, y, 0], [556, y, 227], [0, y, 227], [0, y, 0]], W, None),
    ("ceiling back (white)", [[556, y, 332], [556, y, 559.2], [0, y, 559.2], [0, y, 332]], W, None),
    ("ceiling left (white)", [[556, y, 227], [556, y, 332], [343, y, 332], [343, y, 227]], W, None),
    ("ceiling right (white)", [[213, y, 227], [213, y, 332], [0, y, 332], [0, y, 227]], W, None),
    ("light", [[343, y, 227], [343, y, 332], [213, y, 332], [213, y, 227]], [0.78] * 3, [17.0, 12.0, 4.0]),
    ("back (white)", [[549.6, 0, 559.2], [0, 0, 559.2], [0, y, 559.2], [556, y, 559.2]], W, None),
    ("right wall (green)", [[0, 0, 559.2], [0, 0, 0], [0, y, 0], [0, y, 559.2]], G, None),
]
# The red wall: project the 4th corner onto the plane of the first three.
a, b, c, d = [552.8, 0, 0], [549.6, 0, 559.2], [556, y, 559.2], [556, y, 0]
n = cross(sub(b, a), sub(c, a))
k = dot(n, sub(d, a)) / dot(n, n)
d = [round(d[i] - k * n[i], 6) for i in range(3)]
walls.append(("left wall (red)", [a, b, c, d], R, None))

# Each quad's own subdivision: the floor 32 x 32 (the blocks' shadows and feet; the blocks'
# dark sides see them), the walls and the ceiling 6 x 6, the light and the blocks at the room's
# 4 x 4. 1,452 patches; the book's radiosity chapter ("The Cornell box as shipped") gives the
# measurements against the path tracer that chose it.
OWN_SUBDIVISION = {"floor (white)": 32, "light": None}

quads = []
for name, corners, rho, em in walls:
    q = {"name": name}
    s = OWN_SUBDIVISION.get(name, 6)
    if s:
        q["subdivision"] = s
    q.update({"corners": oriented(corners, room_centre), "reflectance": rho})
    if em:
        q["emission"] = em
    quads.append(q)

blocks = {
    "short block": ([[130, 165, 65], [82, 165, 225], [240, 165, 272], [290, 165, 114]],
                    [[[290, 0, 114], [290, 165, 114], [240, 165, 272], [240, 0, 272]],
                     [[130, 0, 65], [130, 165, 65], [290, 165, 114], [290, 0, 114]],
                     [[82, 0, 225], [82, 165, 225], [130, 165, 65], [130, 0, 65]],
                     [[240, 0, 272], [240, 165, 272], [82, 165, 225], [82, 0, 225]]]),
    "tall block": ([[423, 330, 247], [265, 330, 296], [314, 330, 456], [472, 330, 406]],
                   [[[423, 0, 247], [423, 330, 247], [472, 330, 406], [472, 0, 406]],
                    [[472, 0, 406], [472, 330, 406], [314, 330, 456], [314, 0, 456]],
                    [[314, 0, 456], [314, 330, 456], [265, 330, 296], [265, 0, 296]],
                    [[265, 0, 296], [265, 330, 296], [423, 330, 247], [423, 0, 247]]]),
}
for name, (top, sides) in blocks.items():
    centre = [sum(p[i] for p in top) / 4 for i in range(3)]
    centre[1] /= 2
    quads.append({"name": f"{name} top (white)", "corners": away(top, centre), "reflectance": W})
    for i, s in enumerate(sides):
        quads.append({"name": f"{name} side {i + 1} (white)", "corners": away(s, centre), "reflectance": W})

room = {
    "name": "Cornell box (published geometry, mm; RGB band-average reflectances and RGB light: an approximation)",
    "subdivision": 4,
    "quads": quads,
    "camera": {"position": [278, 273, -800], "look_at": [278, 273, 0], "up": [0, 1, 0],
               "vfov": 39.3077, "width": 256, "height": 256},
}
with open(__file__.replace("make_cornell.py", "cornell-box.json"), "w") as f:
    json.dump(room, f, indent=1)
    f.write("\n")
