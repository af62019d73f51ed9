#!/usr/bin/env python3
"""Writes the hidden-surface benchmarks' 256x256 scenes as RON scene files, for `chiaro render`.

- `random-1000-256.ron`, `random-10000-256.ron`: benches/painter_warnock.rs's `scene(n, 256)`,
  n random triangles with depth complexity about 2, z over [0, 1000], a tilt per triangle;
- `layers-1000-256.ron`: benches/auto.rs's `layers`, 1 000 flat triangles one depth each
  (auto paints them in the painter's order, without a depth buffer).

The same generators (the benches' xorshift64*, the same draws in the same order); the cosines
are Python's, so a coordinate may differ from the bench's in its last bit. BENCHMARKS.md times
`chiaro render` on them ("The drawn polygons").

    python3 scripts/write-bench-scenes.py DIR
"""

import math
import os
import sys

MASK = (1 << 64) - 1


class Rng:
    """benches/common's xorshift64*, bit for bit."""

    def __init__(self, seed):
        self.s = seed

    def next(self):
        x = self.s
        x ^= x >> 12
        x ^= (x << 25) & MASK
        x ^= x >> 27
        self.s = x
        return (((x * 0x2545F4914F6CDD1D) & MASK) >> 11) / float(1 << 53)


def tilt(i, t):
    """benches/painter_warnock.rs's `rng_tilt`."""
    v = i * 0.618034 + t * 0.377
    return ((v - math.floor(v)) - 0.5) * 2.0


def random_triangles(n, side):
    rng = Rng(0x9E3779B97F4A7C15 ^ n)
    s = float(side)
    r = 2.0 * s / math.sqrt(n)
    for i in range(n):
        x, y, z = rng.next() * s, rng.next() * s, rng.next() * 1000.0
        a, b = rng.next() * math.tau, 0.5 + rng.next()

        def p(t, k):
            return (x + k * r * math.cos(a + t), y + k * r * math.sin(a + t), z + tilt(i, t) * r)

        yield "p%d" % i, [p(0.0, 1.0), p(2.1, b), p(4.2, 1.0)]


def layers():
    rng = Rng(0x5EED)
    for k in range(1000):
        x, y, r = rng.next() * 256.0, rng.next() * 256.0, 10.0 + rng.next() * 30.0
        z = 10.0 + k
        vertices = []
        for v in range(3):
            a = math.tau * (v / 3.0 + rng.next() * 0.1)
            vertices.append((x + r * math.cos(a), y + r * math.sin(a), z))
        yield "l%d" % k, vertices


def write(path, side, polygons):
    lines = [
        '(id: "%s", vertices: [%s])' % (name, ", ".join("(%r, %r, %r)" % v for v in vertices))
        for name, vertices in polygons
    ]
    with open(path, "w") as f:
        f.write("(viewport: (width: %d, height: %d), polygons: [\n%s\n])\n" % (side, side, ",\n".join(lines)))


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    os.makedirs(folder, exist_ok=True)
    for n in (1000, 10000):
        write(os.path.join(folder, "random-%d-256.ron" % n), 256, random_triangles(n, 256))
    write(os.path.join(folder, "layers-1000-256.ron"), 256, layers())


if __name__ == "__main__":
    main()
