#!/usr/bin/env python3
"""The Python package against the command line's batch, whole process, side by side.

  PYTHON=build/python-venv/bin/python bench/python_batch.py [--runs N] [--vkx3d build/vkx3d]

The 48 course scenes (../shared/refs/scenes) at 300x200, 4x MSAA, phong, on lavapipe:
  - cli:    `vkx3d --offscreen --quiet --batch LIST`: one process, 48 PNGs;
  - python: one process that imports vkx3d, makes one Renderer and, in a Python loop, loads
            and renders each scene to a numpy array (no PNG), loading the next scene on a
            thread while the current one renders (the GIL is released in both); it prints
            the loop's own time (from making the Renderer to the last picture), which is
            what a running interpreter or notebook pays;
  - python-serial: the same loop without the thread (load, render, load, render...).
Runs alternate between the programs after one untimed warm-up each; each run is timed with
perf_counter around the whole process. The tables gives min/median/max of the wall times, the rates in scenes/s
and each Python rate as a share of the command line's (medians, and the min-max range of the
per-round ratios). Standard library only, apart from the Python being measured.
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
REFS = os.path.normpath(os.path.join(ROOT, "..", "shared", "refs", "scenes"))

LOOP = r"""
import sys, time, warnings, concurrent.futures
import vkx3d
warnings.simplefilter("ignore", vkx3d.SceneWarning)
scenes = sys.argv[2:]
start = time.perf_counter()
with vkx3d.Renderer(device="llvmpipe") as renderer:
    if sys.argv[1] == "serial":
        for path in scenes:
            renderer.render(vkx3d.load(path), width=300, height=200)
    else:
        with concurrent.futures.ThreadPoolExecutor(1) as loader:
            upcoming = loader.submit(vkx3d.load, scenes[0])
            for following in scenes[1:] + [None]:
                scene = upcoming.result()
                if following:
                    upcoming = loader.submit(vkx3d.load, following)
                renderer.render(scene, width=300, height=200)
print(time.perf_counter() - start)
"""


def timed(command):
    """The whole process's wall time, and what it printed last (the Python loop's own time)."""
    start = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    out, err = process.communicate()
    wall = time.perf_counter() - start
    if process.returncode != 0:
        sys.exit(f"{command[0]} failed: {err.decode()}")
    printed = out.decode().split()
    return wall, float(printed[-1]) if printed else None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--vkx3d", default=os.path.join(ROOT, "build", "vkx3d"))
    parser.add_argument("--python", default=os.environ.get("PYTHON", sys.executable))
    args = parser.parse_args()
    scenes = sorted(os.path.join(REFS, d, f) for d in os.listdir(REFS)
                    for f in os.listdir(os.path.join(REFS, d)) if f.endswith(".x3d"))
    assert len(scenes) == 48, len(scenes)
    with tempfile.TemporaryDirectory() as work:
        listing = os.path.join(work, "list.txt")
        with open(listing, "w") as f:
            for i, s in enumerate(scenes):
                f.write(f'"{s}" "{work}/{i}.png" --size 300x200\n')
        programs = {
            "cli": [args.vkx3d, "--offscreen", "--quiet", "--device", "llvmpipe", "--batch", listing],
            "python": [args.python, "-c", LOOP, "prefetch", *scenes],
            "python-serial": [args.python, "-c", LOOP, "serial", *scenes],
        }
        for command in programs.values():
            timed(command)  # warm-up: file cache, pipeline cache
        walls = {name: [] for name in programs}
        loops = {name: [] for name in programs if name != "cli"}
        for _ in range(args.runs):
            for name, command in programs.items():
                wall, loop = timed(command)
                walls[name].append(wall)
                if name in loops:
                    loops[name].append(loop)
    print(f"48 course scenes at 300x200, {args.runs} paired runs (wall seconds: min / median / max)")
    print("whole processes (Python: the interpreter and `import vkx3d`, numpy's included, too):")
    report(walls["cli"], walls)
    print("the Python loop in a running interpreter (the Renderer's device start included)"
          " against the whole cli process:")
    report(walls["cli"], loops)
    # Issue 25's target: the Python loop renders at 90% or more of the command line's rate.
    share = statistics.median(walls["cli"]) / statistics.median(loops["python"])
    print(f"target (issue 25): the Python loop at >= 90% of the batch's rate: {share * 100:.1f}%"
          f" ({'met' if share >= 0.9 else 'not met'})")


def report(cli, table):
    count = 48
    for name, times in table.items():
        rate = count / statistics.median(times)
        line = (f"  {name:14} {min(times):6.3f} {statistics.median(times):6.3f} {max(times):6.3f}"
                f"   {rate:6.1f} scenes/s")
        if name != "cli":
            ratios = [c / t for c, t in zip(cli, times)]
            line += (f"   rate {statistics.median(cli) / statistics.median(times) * 100:5.1f}% of cli"
                     f" (rounds {min(ratios) * 100:.0f}-{max(ratios) * 100:.0f}%)")
        print(line)


if __name__ == "__main__":
    main()
