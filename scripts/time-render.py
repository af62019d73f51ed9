#!/usr/bin/env python3
"""Times `chiaro render --stats` against Mesa's llvmpipe on the z-buffer benchmark's scenes.

The two 1920x1080 scenes of `benches/zbuffer.rs` (the same xorshift generator, so the same
triangles): 100 000 small triangles of about 50 px, 1 000 large ones of about 100 000 px. Each
is written as a RON scene file and rendered by

- `chiaro render SCENE --method zbuffer -o out.png --stats --repeat R --threads N` (N = 1, 2):
  its `render_seconds` (the median of R renders, from the loaded scene to the finished image),
  and `load_seconds` and `encode_seconds` beside it;
- llvmpipe through moderngl on EGL (a depth-tested, flat-coloured draw of the same triangles
  into a 1920x1080 RGBA8 framebuffer with a 24-bit depth buffer, `glFinish` timed, the vertex
  buffer uploaded beforehand), with `LP_NUM_THREADS=1` and `2`: the median of R frames.

It prints one line per scene and thread count with both times and the ratio (llvmpipe's time
over chiaro's: above 1, chiaro is faster). Compare within one run: the host may be shared.

    python3 scripts/time-render.py [--chiaro target/release/chiaro] [--repeat 7] [--keep DIR]

Needs moderngl (`pip install moderngl`; no numpy) and Mesa's EGL and llvmpipe (Debian: libegl1,
libegl-mesa0, libgl1-mesa-dri); without them it says so and times chiaro alone.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

W, H = 1920, 1080
MASK = (1 << 64) - 1


class Rng:
    """benches/zbuffer.rs's xorshift, bit for bit."""

    def __init__(self, seed):
        self.s = seed

    def next(self):
        s = self.s
        s ^= (s << 13) & MASK
        s ^= s >> 7
        s ^= (s << 17) & MASK
        self.s = s
        return (s >> 11) / float(1 << 53)

    def range(self, lo, hi):
        return lo + (hi - lo) * self.next()


def triangles(n, area, seed):
    """benches/zbuffer.rs's `triangles`: random triangles of about `area` pixels."""
    r = Rng(seed)
    leg = (2.0 * area) ** 0.5
    out = []
    for _ in range(n):
        x, y = r.range(0.0, W - leg), r.range(0.0, H - leg)
        z = r.range(1.0, 100.0)
        dzx, dzy = r.range(-0.01, 0.01), r.range(-0.01, 0.01)

        def at(px, py):
            return (px, py, z + dzx * (px - x) + dzy * (py - y))

        a = at(x, y)
        b = at(x + leg * r.range(0.8, 1.2), y)
        c = at(x, y + leg * r.range(0.8, 1.2))
        out.append((a, b, c) if r.next() < 0.5 else (a, c, b))
    return out


def colour(i):
    return ((i % 7) / 7.0, (i % 11) / 11.0, 0.5)


def write_ron(path, tris):
    with open(path, "w") as f:
        f.write(f"(viewport: (width: {W}, height: {H}), polygons: [\n")
        for i, t in enumerate(tris):
            v = ", ".join(f"({p[0]!r}, {p[1]!r}, {p[2]!r})" for p in t)
            c = colour(i)
            f.write(f'(id: "t{i}", colour: ({c[0]!r}, {c[1]!r}, {c[2]!r}), vertices: [{v}]),\n')
        f.write("])\n")


LLVMPIPE = r"""
import json, statistics, sys, time
import array
import moderngl
tris, repeat = json.load(sys.stdin)
W, H = 1920, 1080
ctx = moderngl.create_standalone_context(backend="egl")
assert "llvmpipe" in ctx.info["GL_RENDERER"], ctx.info["GL_RENDERER"]
prog = ctx.program(
    vertex_shader='''#version 330
in vec3 p; in vec3 c; out vec3 v;
void main() { v = c; gl_Position = vec4(p.x / 960.0 - 1.0, 1.0 - p.y / 540.0, (p.z + 10.0) / 60.0 - 1.0, 1.0); }''',
    fragment_shader='''#version 330
in vec3 v; out vec4 f; void main() { f = vec4(v, 1.0); }''',
)
data = []
for i, t in enumerate(tris):
    c = ((i % 7) / 7.0, (i % 11) / 11.0, 0.5)
    for p in t:
        data.extend([p[0], p[1], p[2], *c])
vbo = ctx.buffer(array.array("f", data).tobytes())
vao = ctx.vertex_array(prog, [(vbo, "3f 3f", "p", "c")])
fbo = ctx.framebuffer(color_attachments=[ctx.texture((W, H), 4)], depth_attachment=ctx.depth_texture((W, H)))
fbo.use()
ctx.enable(moderngl.DEPTH_TEST)
times = []
for k in range(repeat + 1):
    start = time.perf_counter()
    fbo.clear(0.0, 0.0, 0.0, 1.0, depth=1.0)
    vao.render(moderngl.TRIANGLES)
    ctx.finish()
    if k:  # the first frame compiles the shaders
        times.append(time.perf_counter() - start)
print(statistics.median(times))
"""


def llvmpipe(tris, repeat, threads):
    env = dict(os.environ, LP_NUM_THREADS=str(threads))
    out = subprocess.run(
        [sys.executable, "-c", LLVMPIPE],
        input=json.dumps([tris, repeat]),
        capture_output=True,
        text=True,
        env=env,
    )
    if out.returncode != 0:
        return None, out.stderr.strip().splitlines()[-1] if out.stderr.strip() else "failed"
    return float(out.stdout), None


def chiaro(binary, scene, out, repeat, threads):
    args = [binary, "render", scene, "--method", "zbuffer", "-o", out, "--stats"]
    args += ["--repeat", str(repeat), "--threads", str(threads)]
    run = subprocess.run(args, capture_output=True, text=True, check=True)
    return json.loads(run.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--chiaro", default="target/release/chiaro")
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--keep", help="write the scene files here and keep them")
    a = ap.parse_args()
    scenes = [
        ("100 000 small", triangles(100_000, 50.0, 0x9E3779B97F4A7C15)),
        ("1 000 large", triangles(1_000, 100_000.0, 0x2545F4914F6CDD1D)),
    ]
    folder = a.keep or tempfile.mkdtemp(prefix="chiaro-time-")
    os.makedirs(folder, exist_ok=True)
    for name, tris in scenes:
        scene = os.path.join(folder, name.replace(" ", "-") + ".ron")
        write_ron(scene, tris)
        for threads in (1, 2):
            s = chiaro(a.chiaro, scene, os.path.join(folder, "out.png"), a.repeat, threads)
            mesa, why = llvmpipe(tris, a.repeat, threads)
            line = (
                f"{name}, {threads} thread(s): chiaro render {s['render_seconds'] * 1e3:.1f} ms"
                f" (load {s['load_seconds']:.3f} s, encode {s['encode_seconds'] * 1e3:.1f} ms)"
            )
            if mesa is None:
                line += f"; llvmpipe unavailable ({why})"
            else:
                ratio = mesa / s["render_seconds"]
                line += f"; llvmpipe LP_NUM_THREADS={threads} {mesa * 1e3:.1f} ms; ratio {ratio:.2f}x"
            print(line, flush=True)
    if not a.keep:
        for f in os.listdir(folder):
            os.remove(os.path.join(folder, f))
        os.rmdir(folder)


if __name__ == "__main__":
    main()
