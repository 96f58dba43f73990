#!/usr/bin/env python3
"""Renders scenes with two vkx3d binaries and lists every scene whose picture, messages or
exit code differ: the check that a refactoring changed nothing a user sees.

    tests/same_output.py --before OLD/vkx3d --after build/vkx3d DIR_OR_FILE...

Every .x3d file under the folders is rendered offscreen on lavapipe at a small size, once at
t = 0 and once as a 3-frame sequence from t = 0.9 (so animation and re-flattening are compared
too). PNG bytes are compared (the encoder is deterministic), and so are stderr and the exit
code, with each binary's path replaced. Not a test: run by hand, its summary goes in notes.
"""
import argparse
import concurrent.futures
import hashlib
import os
import pathlib
import subprocess
import sys
import tempfile

ARGS = ["--offscreen", "--device", "llvmpipe", "-w", "96", "-h", "72"]


def run(binary, scene, out_dir, extra, tag):
    out = os.path.join(out_dir, tag + "_%d.png" if "--frames" in extra else tag + ".png")
    try:
        p = subprocess.run([binary, *ARGS, *extra, str(scene), out], capture_output=True,
                           timeout=120, text=True, errors="replace")
        code, err = p.returncode, p.stderr
    except subprocess.TimeoutExpired:
        code, err = "timeout", ""
    images = []
    for path in sorted(pathlib.Path(out_dir).glob(tag + "*.png")):
        images.append(hashlib.sha256(path.read_bytes()).hexdigest())
        path.unlink()
    return code, err.replace(binary, "vkx3d"), images


def compare(scene, before, after):
    with tempfile.TemporaryDirectory() as tmp:
        diffs = []
        for name, extra in (("still", []), ("frames", ["--frames", "3", "--fps", "1.3", "--time", "0.9"])):
            a = run(before, scene, tmp, extra, "a_" + name)
            b = run(after, scene, tmp, extra, "b_" + name)
            for what, x, y in (("exit code", a[0], b[0]), ("messages", a[1], b[1]), ("pixels", a[2], b[2])):
                if x != y:
                    diffs.append(f"{name} {what}: {x!r} -> {y!r}" if what != "messages" else
                                 f"{name} messages:\n    before: {x.strip()}\n    after:  {y.strip()}")
        return scene, diffs, a[0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--before", required=True)
    ap.add_argument("--after", required=True)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("paths", nargs="+")
    o = ap.parse_args()
    scenes = []
    for p in map(pathlib.Path, o.paths):
        scenes += [p] if p.is_file() else sorted(p.rglob("*.x3d"))
    failed = 0
    codes = {}
    with concurrent.futures.ThreadPoolExecutor(o.jobs) as pool:
        for scene, diffs, code in pool.map(lambda s: compare(s, o.before, o.after), scenes):
            codes[code] = codes.get(code, 0) + 1
            if diffs:
                failed += 1
                print(f"{scene}:\n  " + "\n  ".join(diffs))
    print(f"{len(scenes)} scenes compared (exit codes before: {dict(sorted(codes.items(), key=str))}); "
          f"{failed} differ")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
