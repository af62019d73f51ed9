#!/usr/bin/env python3
"""The figures behind two of the algorithms' limits (BENCHMARKS.md, "The algorithms' limits").

    python3 scripts/measure-limits.py warnock CHIARO [N ...]   # Warnock on an N-vertex circle
    python3 scripts/measure-limits.py splits CHIARO [N ...]    # the painter's splits on N triangles

CHIARO is the chiaro binary (for example target/release/chiaro). `warnock` renders one N-vertex
circle and a triangle at 256 x 256 and prints Warnock's render_seconds and classifications
(the z-buffer's time beside it); `splits` renders N random interpenetrating triangles (fixed
seed) in 64 x 64, scattered or each covering most of the square, and prints the splits the
painter's algorithm needs (or that it refused at its bound), and whether its picture is the
z-buffer's.
"""
import json
import math
import os
import random
import subprocess
import sys
import tempfile


def scene_text(width, height, polygons):
    body = ",\n".join(
        f'  (id: "{name}", vertices: [' + ", ".join(f"({x!r}, {y!r}, {z!r})" for x, y, z in vs) + "])"
        for name, vs in polygons
    )
    return f"(viewport: (width: {width}, height: {height}), polygons: [\n{body}\n])\n"


def render(chiaro, text, method):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "s.ron")
        with open(path, "w") as f:
            f.write(text)
        run = subprocess.run(
            [chiaro, "render", path, "--method", method, "-o", os.path.join(d, "o.png"),
             "--ids", os.path.join(d, "ids.json"), "--stats"],
            capture_output=True, text=True)
        if run.returncode != 0:
            return None, run.stderr.strip()
        with open(os.path.join(d, "ids.json")) as f:
            ids = json.load(f)["ids"]
        return json.loads(run.stdout), ids


def warnock(chiaro, sizes):
    print("| vertices | Warnock render_seconds | classifications | z-buffer render_seconds |")
    print("| --- | --- | --- | --- |")
    for n in sizes:
        circle = [(128 + 100 * math.cos(2 * math.pi * k / n), 128 + 100 * math.sin(2 * math.pi * k / n), 5.0)
                  for k in range(n)]
        text = scene_text(256, 256, [("C", circle), ("T", [(20.0, 20.0, 2.0), (200.0, 60.0, 2.0), (90.0, 230.0, 8.0)])])
        w, _ = render(chiaro, text, "warnock")
        z, _ = render(chiaro, text, "zbuffer")
        print(f"| {n} | {w['render_seconds']:.3f} | {w['warnock']['classifications']} | {z['render_seconds']:.4f} |")


def splits(chiaro, sizes):
    print("| triangles | kind | splits | splits / n² | bound n²/2 + 8n + 16 | pieces painted | seconds | pixels unlike the z-buffer's |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for large in (False, True):
        for n in sizes:
            rng = random.Random(16 + n)
            def vertex(k):
                if large:  # every triangle covers most of the square
                    a = 2 * math.pi * (k / 3 + 0.2 * rng.random())
                    return (32 + 64 * math.cos(a), 32 + 64 * math.sin(a), rng.uniform(1, 10))
                return (rng.uniform(0, 64), rng.uniform(0, 64), rng.uniform(1, 10))
            tris = [(f"P{i}", [vertex(k) for k in range(3)]) for i in range(n)]
            text = scene_text(64, 64, tris)
            kind = "large" if large else "random"
            bound = n * n // 2 + 8 * n + 16
            p, ids = render(chiaro, text, "painter")
            if p is None:
                print(f"| {n} | {kind} | > {bound} (refused) | | {bound} | | | |")
                continue
            _, zids = render(chiaro, text, "zbuffer")
            differ = sum(a != b for a, b in zip(ids, zids))
            s = p["painter"]["splits"]
            print(f"| {n} | {kind} | {s} | {s / n / n:.3f} | {bound} | {p['painter']['painted']} | "
                  f"{p['render_seconds']:.3f} | {differ} |")


if __name__ == "__main__":
    what, chiaro, *rest = sys.argv[1:]
    sizes = [int(a) for a in rest]
    {"warnock": lambda: warnock(chiaro, sizes or [1000, 2000, 4000]),
     "splits": lambda: splits(chiaro, sizes or [10, 20, 40, 80, 160, 320])}[what]()
