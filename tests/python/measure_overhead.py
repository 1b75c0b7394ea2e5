"""What the Python module costs over the celray program, on one scene (default: scenes/default.json).

    PYTHONPATH=build/python python3 tests/python/measure_overhead.py [SCENE] [--runs N]

Interleaves N runs (default 7) of: `celray render SCENE -o X.png --verbose` (its stage times and
its wall time as a process), the module's load_scene / render / write_image in this process, and
the same three calls as a fresh `python3` process; prints the median of each. Not a test: it
asserts nothing, it measures.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

import celray

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.abspath(os.path.join(HERE, "..", ".."))
CELRAY_EXE = os.environ.get("CELRAY_EXE", os.path.join(SOURCE_DIR, "build", "tracer", "cli", "celray"))


def wall(command, **kwargs):
    start = time.perf_counter()
    subprocess.run(command, check=True, capture_output=True, **kwargs)
    return time.perf_counter() - start


def cli_stages(scene, out):
    start = time.perf_counter()
    run = subprocess.run([CELRAY_EXE, "render", scene, "-o", out, "--verbose"], check=True, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    times = dict((k, float(v)) for k, v in re.findall(r"(\w[\w ]*?) ([0-9.]+) s", run.stderr.split("times:", 1)[1].splitlines()[0]))
    return seconds, times


def module_stages(scene, out):
    t0 = time.perf_counter()
    loaded = celray.load_scene(scene)
    t1 = time.perf_counter()
    stats = {}
    image = celray.render(loaded, stats=stats)
    t2 = time.perf_counter()
    celray.write_image(image, out)
    t3 = time.perf_counter()
    inside = stats["validate_seconds"] + stats["build_seconds"] + stats["render_seconds"]
    return {"load": t1 - t0, "render": t2 - t1, "write": t3 - t2, "bvh + trace": stats["build_seconds"] + stats["render_seconds"],
            "overhead": (t2 - t1) - inside}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", default=os.path.join(SOURCE_DIR, "scenes", "default.json"))
    parser.add_argument("--runs", type=int, default=7)
    args = parser.parse_args()
    program = ("import celray; s = celray.load_scene(%r); celray.write_image(celray.render(s), %r)")
    rows = {}
    add = lambda key, value: rows.setdefault(key, []).append(value)
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, PYTHONPATH=os.path.dirname(celray.__file__))
        module_stages(args.scene, os.path.join(tmp, "warm.png"))  # page in the meshes and the library
        for _ in range(args.runs):
            seconds, times = cli_stages(args.scene, os.path.join(tmp, "cli.png"))
            add("process: celray render", seconds)
            add("  load (+ normals)", times.get("load", 0) + times.get("normals", 0))
            add("  bvh + trace", times.get("bvh", 0) + times.get("trace", 0) + times.get("lines", 0))
            add("  write png", times.get("write", 0))
            stages = module_stages(args.scene, os.path.join(tmp, "py.png"))
            add("module: load_scene", stages["load"])
            add("module: render", stages["render"])
            add("  bvh + trace (its stats)", stages["bvh + trace"])
            add("  the rest: device, scene copy, thread, result", stages["overhead"])
            add("module: write_image png", stages["write"])
            add("process: python3 (import + the three calls)",
                wall([sys.executable, "-c", program % (args.scene, os.path.join(tmp, "proc.png"))], env=env))
            add("process: python3 -c 'import celray'", wall([sys.executable, "-c", "import celray"], env=env))
    print(f"{args.scene}, median of {args.runs} runs, load average {os.getloadavg()[0]:.2f}")
    for key, values in rows.items():
        print(f"{key:48s} {statistics.median(values) * 1000:9.1f} ms")


if __name__ == "__main__":
    main()
