#!/usr/bin/env python3
"""Parse time of the same scenes in each encoding (issue 19): XML against ClassicVRML and JSON,
and the same mesh in XML, ClassicVRML and binary glTF (issue 24).

  bench/encodings.py [--vkx3d build/vkx3d] [--runs N] [--work DIR]

Two sets: vkx3d's own scenes (scenes/*.x3d against X_ITE's conversions of them in
tests/encodings/classic and tests/encodings/json, summed over the scenes), and a grid of 1M
triangles (bench/make_mesh.py, its XML, ClassicVRML and .glb twins). Each run is one `vkx3d
--offscreen --stats` process per file, the encodings alternating; the figure is the "parse"
phase (the file read, its front end and the SceneBuilder), and for the grid also parse +
flatten (what loading the model costs before the GPU: glTF's triangles need no triangulation). Prints the median with min and max
over the runs and the ratio of medians to XML. Standard library only.
"""
import argparse
import os
import pathlib
import statistics
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def phases_ms(vkx3d, scene, out):
    p = subprocess.run([vkx3d, "--offscreen", "--stats", "--quiet", "--size", "64x48", str(scene), out],
                       capture_output=True, text=True)
    phases = {}
    for line in p.stderr.splitlines():
        words = line.split()
        if line.startswith("vkx3d: stats: ") and len(words) >= 4 and words[2] in ("parse", "flatten"):
            phases[words[2]] = float(words[3])
    if "parse" not in phases:
        raise RuntimeError(f"{scene}: no parse figure (exit {p.returncode}): {p.stderr[-300:]}")
    return phases


def parse_ms(vkx3d, scene, out):
    return phases_ms(vkx3d, scene, out)["parse"]


def row(name, samples, base):
    med = statistics.median(samples)
    ratio = "" if base is None else f"{med / base:6.2f}x"
    print(f"  {name:10s} {med:10.2f} ms  (min {min(samples):.2f}, max {max(samples):.2f})  {ratio}")
    return med


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--vkx3d", default=str(ROOT / "build/vkx3d"))
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--work", default="/tmp/vkx3d-bench-encodings")
    a = ap.parse_args()
    work = pathlib.Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    out = str(work / "out.png")

    # The own scenes: those X_ITE converted to both encodings.
    pairs = []
    for classic in sorted((ROOT / "tests/encodings/classic").glob("*.x3dv")):
        xml = ROOT / "scenes" / (classic.stem + ".x3d")
        json = ROOT / "tests/encodings/json" / (classic.stem + ".x3dj")
        if xml.exists() and json.exists():
            pairs.append({"XML": xml, "ClassicVRML": classic, "JSON": json})
    totals = {k: [] for k in ("XML", "ClassicVRML", "JSON")}
    for _ in range(a.runs):
        run = {k: 0.0 for k in totals}
        for files in pairs:
            for k in totals:
                run[k] += parse_ms(a.vkx3d, files[k], out)
        for k in totals:
            totals[k].append(run[k])
    print(f"{len(pairs)} scenes of scenes/ (sum of parse times), {a.runs} runs:")
    base = row("XML", totals["XML"], None)
    for k in ("ClassicVRML", "JSON"):
        row(k, totals[k], base)

    grid_xml, grid_raw = work / "grid_1m.x3d", work / "grid_1m.raw"
    grid_classic, grid_glb = work / "grid_1m.x3dv", work / "grid_1m.glb"
    if not grid_glb.exists():
        subprocess.run([sys.executable, str(ROOT / "bench/make_mesh.py"), "grid", "1000000", str(grid_xml),
                        str(grid_raw), str(grid_classic), str(grid_glb)], check=True, stdout=subprocess.DEVNULL)
    files = (("XML", grid_xml), ("ClassicVRML", grid_classic), ("glTF", grid_glb))
    grid = {k: [] for k, _ in files}
    loads = {k: [] for k, _ in files}
    for _ in range(a.runs):
        for k, f in files:
            phases = phases_ms(a.vkx3d, f, out)
            grid[k].append(phases["parse"])
            loads[k].append(phases["parse"] + phases.get("flatten", 0.0))
    print(f"the 1M-triangle grid ({os.path.getsize(grid_xml) >> 20} MB of XML, "
          f"{os.path.getsize(grid_glb) >> 20} MB of glb), {a.runs} runs, parse:")
    base = row("XML", grid["XML"], None)
    for k in ("ClassicVRML", "glTF"):
        row(k, grid[k], base)
    print("  parse + flatten:")
    base = row("XML", loads["XML"], None)
    for k in ("ClassicVRML", "glTF"):
        row(k, loads[k], base)
    return 0


if __name__ == "__main__":
    sys.exit(main())
