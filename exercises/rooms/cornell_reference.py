"""An independent reference for luz's radiosity: the Cornell box path-traced by Mitsuba 3.

It reads exercises/rooms/cornell-box.json (the same quads, reflectances and emission luz uses),
builds the scene for Mitsuba 3 (every quad a one-sided diffuse mesh wound as in the file, the
light an area emitter of radiance E/pi), and measures each patch of luz's subdivision: rays are
aimed straight at points spread over the patch (K x K strata, jittered, weighted by the
bilinear map's area), from just in front of it, and the patch's radiosity is B = pi x the mean
radiance that comes back (a Lambertian surface leaves the same radiance in every direction). The
noise is the standard error over independent passes. It writes cornell-reference.json beside
the room: per patch and per quad, B (RGB) and its standard error.

With --image PNG it renders the room's camera view instead (the path tracer, --image-spp paths
per pixel, a box filter) and tone-maps it as luz does: round(255 clamp(pi L x exposure)^(1/2.2)),
pi L being the radiosity a Lambertian surface of radiance L has; pass the exposure luz reports
("image written to ... (exposure X)") so the two images compare like with like:
    luz radiosity exercises/rooms/cornell-box.json --subdivision 12 --resolution 128 -o luz.png
    .../python exercises/rooms/cornell_reference.py --image ref.png --exposure X

Install and run (the CPU variant llvm_ad_rgb needs Debian's libllvm19):
    python3 -m venv /tmp/mi && /tmp/mi/bin/pip install mitsuba==3.6.4 numpy
    apt-get install libllvm19
    DRJIT_LIBLLVM_PATH=/usr/lib/x86_64-linux-gnu/libLLVM.so.19.1 \\
        /tmp/mi/bin/python exercises/rooms/cornell_reference.py [--subdivision 4] [--passes 24]
"""
import argparse
import json
import math
import os
import tempfile
import time

import drjit as dr
import mitsuba as mi

HERE = os.path.dirname(os.path.abspath(__file__))


def bilinear(q, u, v):
    return [q[0][k] * (1 - u) * (1 - v) + q[1][k] * u * (1 - v) + q[2][k] * u * v
            + q[3][k] * (1 - u) * v for k in range(3)]


def sub(a, b):
    return [a[k] - b[k] for k in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    return math.sqrt(sum(x * x for x in a))


def jacobian(q, u, v):
    """|dP/du x dP/dv| of the bilinear map at (u, v)."""
    du = [(q[1][k] - q[0][k]) * (1 - v) + (q[2][k] - q[3][k]) * v for k in range(3)]
    dv = [(q[3][k] - q[0][k]) * (1 - u) + (q[2][k] - q[1][k]) * u for k in range(3)]
    return norm(cross(du, dv))


def rgb(c):
    return [float(c)] * 3 if isinstance(c, (int, float)) else [float(x) for x in c]


def scene_of(room, folder):
    shapes = {}
    for i, quad in enumerate(room["quads"]):
        q = quad["corners"]
        path = os.path.join(folder, f"q{i}.obj")
        with open(path, "w") as f:
            for p in q:
                f.write("v %r %r %r\n" % tuple(p))
            f.write("f 1 2 3\nf 1 3 4\n")  # the quad's winding: its normal into the room
        shape = {"type": "obj", "filename": path, "face_normals": True,
                 "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb",
                                                             "value": rgb(quad["reflectance"])}}}
        e = rgb(quad.get("emission", 0.0))
        if max(e) > 0:
            # Emitted radiosity E is pi times the (uniform) radiance.
            shape["emitter"] = {"type": "area",
                                "radiance": {"type": "rgb", "value": [x / math.pi for x in e]}}
        shapes[f"quad{i}"] = shape
    return mi.load_dict({"type": "scene", "integrator": {"type": "path", "max_depth": -1},
                         **shapes})


def render_image(scene, cam, a):
    """The camera's view, tone-mapped as luz tone-maps its renders, written as an 8-bit PNG."""
    import numpy as np
    sensor = mi.load_dict({
        "type": "perspective", "fov": cam["vfov"], "fov_axis": "y",
        "to_world": mi.ScalarTransform4f().look_at(origin=cam["position"],
                                                   target=cam["look_at"], up=cam["up"]),
        "film": {"type": "hdrfilm", "width": cam["width"], "height": cam["height"],
                 "rfilter": {"type": "box"}},
        "sampler": {"type": "independent", "sample_count": a.image_spp}})
    start = time.time()
    L = np.array(mi.render(scene, sensor=sensor, spp=a.image_spp))[:, :, :3]
    v = np.clip(math.pi * L * a.exposure, 0.0, 1.0)
    levels = np.round(255.0 * v ** (1.0 / 2.2)).astype(np.uint8)
    mi.util.write_bitmap(a.image, levels, write_async=False)
    print(f"{a.image}: {cam['width']} x {cam['height']}, {a.image_spp} paths per pixel, "
          f"exposure {a.exposure} ({time.time() - start:.0f} s)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--subdivision", type=int, default=4)
    ap.add_argument("--strata", type=int, default=8, help="K: K x K points per patch")
    ap.add_argument("--spp", type=int, default=64, help="paths per point and pass")
    ap.add_argument("--passes", type=int, default=24)
    ap.add_argument("--room", default=os.path.join(HERE, "cornell-box.json"))
    ap.add_argument("--out", default=os.path.join(HERE, "cornell-reference.json"))
    ap.add_argument("--image", help="render the camera's view to this PNG instead")
    ap.add_argument("--exposure", type=float, default=1.0, help="the image's exposure")
    ap.add_argument("--image-spp", type=int, default=1024, help="paths per pixel of the image")
    a = ap.parse_args()
    mi.set_variant("llvm_ad_rgb")
    room = json.load(open(a.room))
    scale = max(abs(x) for q in room["quads"] for p in q["corners"] for x in p)
    with tempfile.TemporaryDirectory() as folder:
        scene = scene_of(room, folder)
    if a.image:
        render_image(scene, room["camera"], a)
        return
    s, k = a.subdivision, a.strata
    # Points, directions and weights for every patch, in luz's patch order (quad, row j, column i).
    origins, dirs, weights, patch_of, patches = [], [], [], [], []
    import random
    rng = random.Random(1)
    for qi, quad in enumerate(room["quads"]):
        q = quad["corners"]
        n = cross(sub(q[2], q[0]), sub(q[3], q[1]))
        n = [x / norm(n) for x in n]
        for j in range(s):
            for i in range(s):
                pid = len(patches)
                patches.append({"quad": qi, "i": i, "j": j})
                for b in range(k):
                    for c in range(k):
                        u = (i + (c + rng.random()) / k) / s
                        v = (j + (b + rng.random()) / k) / s
                        p = bilinear(q, u, v)
                        off = 1e-6 * scale
                        origins.append([p[t] + n[t] * off for t in range(3)])
                        dirs.append([-x for x in n])
                        weights.append(jacobian(q, u, v))
                        patch_of.append(pid)
    m = len(origins)
    ox, oy, oz = (mi.Float([o[t] for o in origins]) for t in range(3))
    dx, dy, dz = (mi.Float([d[t] for d in dirs]) for t in range(3))
    idx = dr.tile(mi.UInt32(list(range(m))), a.spp)
    sampler = mi.load_dict({"type": "independent"})
    integ = scene.integrator()
    per_pass = []
    start = time.time()
    for pas in range(a.passes):
        sampler.seed(1000 + pas, m * a.spp)
        ray = mi.Ray3f(mi.Point3f(dr.gather(mi.Float, ox, idx), dr.gather(mi.Float, oy, idx),
                                  dr.gather(mi.Float, oz, idx)),
                       mi.Vector3f(dr.gather(mi.Float, dx, idx), dr.gather(mi.Float, dy, idx),
                                   dr.gather(mi.Float, dz, idx)))
        L, _, _ = integ.sample(scene, sampler, ray)
        # Mean over the spp paths of each point.
        point = [dr.zeros(mi.Float, m) for _ in range(3)]
        for t in range(3):
            dr.scatter_reduce(dr.ReduceOp.Add, point[t], L[t] / a.spp, idx)
        vals = [point[t].numpy() for t in range(3)]
        sums = [[0.0, 0.0, 0.0] for _ in patches]
        wsum = [0.0 for _ in patches]
        for r in range(m):
            pid, w = patch_of[r], weights[r]
            wsum[pid] += w
            for t in range(3):
                sums[pid][t] += w * float(vals[t][r])
        per_pass.append([[math.pi * sums[p][t] / wsum[p] for t in range(3)]
                         for p in range(len(patches))])
        print(f"pass {pas + 1}/{a.passes} ({time.time() - start:.0f} s)", flush=True)
    npass = len(per_pass)
    for p, rec in enumerate(patches):
        mean = [sum(pp[p][t] for pp in per_pass) / npass for t in range(3)]
        var = [sum((pp[p][t] - mean[t]) ** 2 for pp in per_pass) / (npass - 1) for t in range(3)]
        rec["B"] = mean
        rec["stderr"] = [math.sqrt(v / npass) for v in var]
    quads = []
    for qi, quad in enumerate(room["quads"]):
        q = quad["corners"]
        own = [p for p in patches if p["quad"] == qi]
        # Patch areas (the bilinear map's, by the midpoint of each patch's own 2 x 2 strata).
        areas = []
        for rec in own:
            i, j = rec["i"], rec["j"]
            areas.append(sum(jacobian(q, (i + (c + .5) / 2) / s, (j + (b + .5) / 2) / s)
                             for b in range(2) for c in range(2)))
        tot = sum(areas)
        b = [sum(ar * rec["B"][t] for ar, rec in zip(areas, own)) / tot for t in range(3)]
        err = [math.sqrt(sum((ar / tot * rec["stderr"][t]) ** 2 for ar, rec in zip(areas, own)))
               for t in range(3)]
        quads.append({"name": quad.get("name", f"quad {qi}"), "B": b, "stderr": err})
    out = {"about": "Mitsuba 3 (%s, llvm_ad_rgb, path tracer, max_depth -1) per-patch radiosity "
                    "of %s; B = pi x mean radiance over %d x %d jittered points per patch, %d "
                    "paths per point per pass, %d passes; stderr over the passes. Made by "
                    "exercises/rooms/cornell_reference.py." % (
                        mi.__version__, os.path.basename(a.room), k, k, a.spp, npass),
           "subdivision": s, "quads": quads, "patches": patches}
    with open(a.out, "w") as f:
        json.dump(out, f, indent=1)
    for qd in quads:
        rel = max(e / v for e, v in zip(qd["stderr"], qd["B"]) if v > 0) if max(qd["B"]) > 0 else 0
        print(f'{qd["name"]:28s} B = {qd["B"][0]:.5f} {qd["B"][1]:.5f} {qd["B"][2]:.5f}'
              f'  (rel. stderr {100 * rel:.3f} %)')


if __name__ == "__main__":
    main()
