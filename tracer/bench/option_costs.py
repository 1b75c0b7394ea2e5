#!/usr/bin/env python3
"""The render-time cost of each toon-model, light and output option at 1920x1080.

Renders scenes/default.json once per variant below with `celray render --verbose`, round robin
(every variant once, then again, RUNS times) so that a machine whose load drifts charges every
variant alike, and prints per variant the median of the `trace` stage (trace + shade + framebuffer),
of the `write` stage, of making and writing the passes (`--aov`) and of the whole process, the
trace and the process each against the `seed` row.

    tracer/bench/option_costs.py BUILD_DIR [RUNS] [--size WxH]

Standard library only. The scenes it renders are written to a temporary folder (mesh paths made
absolute); nothing in the source tree changes."""
import copy
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

BANDS = [{"above": 0, "level": 0.2}, {"above": 0.4, "level": 0.6}, {"above": 0.8, "level": 1.0}]
FILLS = [
    {"type": "directional", "direction": [1, -0.3, 0.4], "color": [0.35, 0.45, 0.9], "intensity": 0.6},
    {"type": "spot", "position": [2.6, 3.2, 2.2], "direction": [-1.1, -1.6, -1.0], "color": [1.0, 0.75, 0.35],
     "intensity": 0.5, "innerAngle": 18, "outerAngle": 28},
    {"type": "point", "position": [-3, 2, 2], "color": [0.9, 0.4, 0.4], "intensity": 0.4},
]


def toon(**keys):
    return lambda s: s["toon"].update(keys)


def lights(count):
    def edit(s):
        key = s.pop("light")
        s["lights"] = [{"type": "point", "position": key["position"][:3], "color": key["color"], "key": True}] + FILLS[:count]
    return edit


def ramp_scene(work):
    path = os.path.join(work, "ramp.png")
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "golden"))
    from toon_model_pictures import write_png
    write_png(path, 4, 1, [bytes([40, 30, 60, 120, 90, 110, 200, 170, 140, 255, 250, 235])])
    return toon(preset="point", ramp=path)


def variants(work):
    """(name, scene edit or None, extra command-line options)."""
    return [
        ("seed", None, []),
        ("preset point", None, ["--preset", "point"]),
        ("preset cel (lines on)", None, ["--preset", "cel"]),
        ("preset soft", None, ["--preset", "soft"]),
        ("bands (3 flat)", toon(preset="point", bands=BANDS), []),
        ("bands + softness 0.2", toon(preset="point", bands=BANDS, softness=0.2), []),
        ("ramp (4 texels)", ramp_scene(work), []),
        ("bands + shadowTint", toon(preset="point", bands=BANDS, shadowTint=[0.4, 0.4, 0.7]), []),
        ("bands + highlight", toon(preset="point", bands=BANDS, highlight={"threshold": 0.95, "color": [1, 1, 1]}), []),
        ("bands + rim", toon(preset="point", bands=BANDS, rim={"threshold": 0.35, "width": 0.05, "color": [1, 0.9, 0.5]}), []),
        ("+1 fill light", lights(1), []),
        ("+3 fill lights", lights(3), []),
        ("--shadows", None, ["--shadows"]),
        ("+3 fill lights --shadows", lights(3), ["--shadows"]),
        ("--lines", None, ["--lines"]),
        ("--alpha", None, ["--alpha"]),
        ("--color-space srgb", None, ["--color-space", "srgb"]),
        ("--samples 4", None, ["--samples", "4"]),
        ("--samples 4 --filter gaussian", None, ["--samples", "4", "--filter", "gaussian"]),
        ("--samples 4 --filter blackman-harris", None, ["--samples", "4", "--filter", "blackman-harris"]),
        ("--aov (all passes)", None, ["--aov", "AOV"]),
    ]


STAGE = re.compile(r"times: (.*)")


def run_once(celray, scene, options, size, work):
    out = os.path.join(work, "out.png")
    options = [os.path.join(work, "passes.exr") if o == "AOV" else o for o in options]
    start = time.perf_counter()
    done = subprocess.run([celray, "render", scene, "--size", size, "-v", "-o", out, *options],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit(f"celray render {' '.join(options)} failed:\n{done.stdout}")
    found = STAGE.search(done.stdout)
    stages = dict((k, float(v)) for k, v in re.findall(r"(\w[\w ]*?) ([0-9.]+) s", found.group(1))) if found else {}
    passes = stages.get("passes", 0.0) + stages.get("write passes", 0.0)
    return stages.get("trace", float("nan")), stages.get("write", float("nan")), passes, wall


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--size")]
    size = "1920x1080"
    for n, a in enumerate(sys.argv):
        if a == "--size" and n + 1 < len(sys.argv):
            size = sys.argv[n + 1]
            args.remove(size)
    if not args:
        raise SystemExit(__doc__)
    celray = os.path.join(os.path.abspath(args[0]), "tracer", "cli", "celray")
    runs = int(args[1]) if len(args) > 1 else 5
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    base = json.load(open(os.path.join(root, "scenes", "default.json")))
    for o in base["objects"]:
        o["mesh"] = os.path.join(root, "scenes", o["mesh"])
    with tempfile.TemporaryDirectory() as work:
        cases = []
        for n, (name, edit, options) in enumerate(variants(work)):
            scene = copy.deepcopy(base)
            if edit:
                edit(scene)
            path = os.path.join(work, f"variant{n}.json")
            json.dump(scene, open(path, "w"))
            cases.append((name, path, options, []))
        for r in range(runs):
            print(f"round {r + 1} of {runs} ({len(cases)} variants)", file=sys.stderr, flush=True)
            for name, path, options, samples in cases:
                samples.append(run_once(celray, path, options, size, work))
    load = os.getloadavg()[0]
    print(f"celray render scenes/default.json --size {size}, median of {runs} round-robin runs, load average {load:.1f}")
    print(f"{'variant':38} {'trace s':>8} {'x seed':>7} {'write s':>8} {'passes s':>8} {'process s':>9} {'x seed':>7}")
    seed = None
    for name, _, _, samples in cases:
        trace = statistics.median(s[0] for s in samples)
        write = statistics.median(s[1] for s in samples)
        passes = statistics.median(s[2] for s in samples)
        wall = statistics.median(s[3] for s in samples)
        seed = seed or (trace, wall)
        print(f"{name:38} {trace:8.3f} {trace / seed[0]:7.2f} {write:8.3f} {passes:8.3f} {wall:9.3f} {wall / seed[1]:7.2f}")


if __name__ == "__main__":
    main()
