"""Frames a second of a Python turntable with the BVH kept (celray.TraceScene), against a fresh
render per frame, on a ~1M-triangle sphere at 1280x720 with lines.

    PYTHONPATH=build/python python3 tests/python/measure_turntable.py [--frames 36] [--triangles 1000000]

Three cases, each over FRAMES frames: the camera orbits the mesh (the BVH kept: no update needed),
the same with celray.render(scene) building the BVH each frame, and the mesh itself turning
(scene.objects[0].matrix set, traced.update(scene)) built with instancing "always" (the move costs
the top level only) and "auto" (the mesh is baked: a move re-copies its vertices and rebuilds).
Prints seconds per frame and frames a second. Not a test: it asserts nothing, it measures.
"""
import argparse
import math
import time

import numpy as np

import celray


def sphere(triangles):
    """A latitude-longitude unit sphere of about `triangles` triangles (2 * segments * (rings - 1))."""
    rings = max(3, int(round(math.sqrt(triangles / 4.0))))
    segments = 2 * rings
    theta = np.pi * np.arange(1, rings) / rings
    phi = 2.0 * np.pi * np.arange(segments) / segments
    t, p = np.meshgrid(theta, phi, indexing="ij")
    body = np.stack([np.sin(t) * np.cos(p), np.cos(t), -np.sin(t) * np.sin(p)], axis=-1).reshape(-1, 3)
    positions = np.concatenate([[[0.0, 1.0, 0.0]], body, [[0.0, -1.0, 0.0]]]).astype(np.float32)
    last = len(positions) - 1
    ring = lambda r, s: 1 + (r - 1) * segments + (s % segments)
    s = np.arange(segments)
    tris = [np.stack([np.zeros(segments, int), ring(1, s), ring(1, s + 1)], 1),
            np.stack([np.full(segments, last), ring(rings - 1, s + 1), ring(rings - 1, s)], 1)]
    r, s = np.meshgrid(np.arange(1, rings - 1), np.arange(segments), indexing="ij")
    a, b, c, d = ring(r, s), ring(r + 1, s), ring(r + 1, s + 1), ring(r, s + 1)
    tris.append(np.stack([a, b, c], -1).reshape(-1, 3))
    tris.append(np.stack([a, c, d], -1).reshape(-1, 3))
    return positions, positions.copy(), np.concatenate(tris).astype(np.int32)


def camera_at(angle):
    return celray.Camera(eye=(3.2 * math.sin(angle), 1.2, 3.2 * math.cos(angle)), target=(0, 0, 0), fovy=40, near=0.1, far=20)


def turn(angle):
    m = np.eye(4, dtype=np.float32)
    c, s = math.cos(angle), math.sin(angle)
    m[0, 0], m[0, 2], m[2, 0], m[2, 2] = c, s, -s, c
    return m


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--frames", type=int, default=36)
    parser.add_argument("--triangles", type=int, default=1000000)
    args = parser.parse_args()
    positions, normals, triangles = sphere(args.triangles)
    scene = celray.Scene(1280, 720)
    scene.lines = celray.LineStyle(width=2.0)
    scene.add_object(positions, triangles, normals=normals, name="sphere")
    print("%d triangles, 1280x720, lines, %d frames" % (scene.objects[0].triangle_count, args.frames))
    step = 2.0 * math.pi / args.frames

    def report(name, seconds):
        print("%-44s %.3f s/frame  %.2f frames/s" % (name, seconds / args.frames, args.frames / seconds))

    start = time.perf_counter()
    traced = celray.TraceScene(scene)
    print("%-44s %.3f s" % ("TraceScene build", time.perf_counter() - start))
    start = time.perf_counter()
    for f in range(args.frames):
        scene.camera = camera_at(f * step)
        celray.render(scene, traced=traced)
    report("camera orbit, BVH kept", time.perf_counter() - start)

    start = time.perf_counter()
    for f in range(args.frames):
        scene.camera = camera_at(f * step)
        celray.render(scene)
    report("camera orbit, BVH built each frame", time.perf_counter() - start)

    scene.camera = camera_at(0.3)
    for instancing in ("always", "auto"):
        traced = celray.TraceScene(scene, instancing=instancing)
        start = time.perf_counter()
        for f in range(args.frames):
            scene.objects[0].matrix = turn(f * step + 0.01)
            traced.update(scene)
            celray.render(scene, traced=traced)
        report("object turning, update (instancing %s)" % instancing, time.perf_counter() - start)


if __name__ == "__main__":
    main()
