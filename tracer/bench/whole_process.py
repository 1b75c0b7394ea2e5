#!/usr/bin/env python3
"""Whole-process times and peak memory of the common runs, the way a user meets them.

    tracer/bench/whole_process.py BUILD_DIR [RUNS]

Runs each case below RUNS times (default 7), round robin, and prints the median wall time (process
start to exit, measured around the child) and the median peak RSS (GNU time's, from a second run),
and for the render cases the medians of the `--verbose` stages. The meshes are spheres written as
binary little-endian PLY files (float xyz, uchar-count int indices, the layout scanners and
exporters write) into a temporary folder, with NumPy; nothing in the source tree changes. Run it
on a quiet machine, with a warm page cache: the first round is not counted."""
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np


def write_sphere_ply(path, triangles):
    """A UV sphere of about `triangles` triangles (2·rings·segments)."""
    rings = int(round((triangles / 4) ** 0.5))
    segments = 2 * rings
    theta = np.linspace(0.0, np.pi, rings + 1)[1:-1]
    phi = np.linspace(0.0, 2 * np.pi, segments, endpoint=False)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    ring_points = np.stack([np.sin(t) * np.cos(p), np.cos(t), np.sin(t) * np.sin(p)], axis=-1).reshape(-1, 3)
    points = np.concatenate([[[0.0, 1.0, 0.0]], ring_points, [[0.0, -1.0, 0.0]]]).astype("<f4")
    faces = []
    ring = lambda r, s: 1 + r * segments + (s % segments)
    s = np.arange(segments)
    faces.append(np.stack([np.zeros(segments, int), ring(0, s + 1), ring(0, s)], axis=1))
    for r in range(rings - 2):
        a, b, c, d = ring(r, s), ring(r, s + 1), ring(r + 1, s), ring(r + 1, s + 1)
        faces.append(np.stack([a, b, d], axis=1))
        faces.append(np.stack([a, d, c], axis=1))
    bottom = len(points) - 1
    faces.append(np.stack([ring(rings - 2, s), ring(rings - 2, s + 1), np.full(segments, bottom)], axis=1))
    faces = np.concatenate(faces)
    record = np.zeros(len(faces), dtype=[("n", "u1"), ("i", "<i4", (3,))])
    record["n"] = 3
    record["i"] = faces
    with open(path, "wb") as f:
        f.write((f"ply\nformat binary_little_endian 1.0\nelement vertex {len(points)}\nproperty float x\n"
                 f"property float y\nproperty float z\nelement face {len(faces)}\n"
                 "property list uchar int vertex_indices\nend_header\n").encode())
        f.write(points.tobytes())
        f.write(record.tobytes())
    return len(faces)


def run(command, work):
    # The peak RSS from GNU time, a small process of its own: a child forked from this Python (which
    # holds the meshes' arrays) would count the parent's pages until its exec.
    # The wall time from a run of its own, without GNU time's process start in it.
    peak = os.path.join(work, "peak.txt")
    subprocess.run(["/usr/bin/time", "-f", "%M", "-o", peak, *command], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    start = time.perf_counter()
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(command)} failed:\n{done.stdout}")
    found = re.search(r"times: (.*)", done.stdout)
    stages = {k: float(v) for k, v in re.findall(r"(\w[\w ]*?) ([0-9.]+) s", found.group(1))} if found else {}
    return wall, float(open(peak).read().split()[-1]) / 1024.0, stages


def main():
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    celray = os.path.join(os.path.abspath(sys.argv[1]), "tracer", "cli", "celray")
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 7
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    with tempfile.TemporaryDirectory() as work:
        print("writing the sphere meshes", file=sys.stderr, flush=True)
        one = os.path.join(work, "sphere_1m.ply")
        ten = os.path.join(work, "sphere_10m.ply")
        counts = {one: write_sphere_ply(one, 1_000_000), ten: write_sphere_ply(ten, 10_000_000)}
        png = os.path.join(work, "out.png")
        cases = [
            ("celray --version", [celray, "--version"]),
            ("default scene -> PNG", [celray, "render", os.path.join(root, "scenes", "default.json"), "-o", png, "-v"]),
            (f"{counts[one] / 1e6:.2f}M-triangle PLY, 1920x1080 -> PNG", [celray, "render", one, "--size", "1920x1080", "-o", png, "-v"]),
            (f"{counts[ten] / 1e6:.2f}M-triangle PLY, 1920x1080 -> PNG", [celray, "render", ten, "--size", "1920x1080", "-o", png, "-v"]),
        ]
        results = {name: [] for name, _ in cases}
        for r in range(runs + 1):
            print(f"round {r + 1} of {runs + 1}{' (warm-up, not counted)' if r == 0 else ''}", file=sys.stderr, flush=True)
            for name, command in cases:
                sample = run(command, work)
                if r > 0:
                    results[name].append(sample)
    load = os.getloadavg()[0]
    print(f"whole process, median of {runs} round-robin runs after a warm-up round, load average {load:.2f} at the end")
    print(f"{'case':44} {'wall ms':>8} {'peak MiB':>9}  stages (median s)")
    for name, _ in cases:
        samples = results[name]
        wall = statistics.median(s[0] for s in samples) * 1000
        rss = statistics.median(s[1] for s in samples)
        keys = [k for k in samples[0][2] if k in ("load", "normals", "bvh", "bvh wait", "trace", "write")]
        stages = ", ".join(f"{k} {statistics.median(s[2][k] for s in samples):.3f}" for k in keys)
        print(f"{name:44} {wall:8.1f} {rss:9.1f}  {stages}")


if __name__ == "__main__":
    main()
