#!/usr/bin/env python3
"""vkx3d against view3dscene and the Vulkan floor, whole process, side by side (issue 8).

  bench/bench.py [--runs N] [--cases a,b,...] [--scaling] [--quick] [--work DIR]

Each case is run --runs times (default 5) per program, the programs alternating, after one
untimed warm-up each (the pipeline cache and the file cache are warm, as a user's second run
is). A run is one whole process (a list of processes for view3dscene's batch: one per scene),
measured with os.wait4: wall time, CPU time (user + system, children included) and peak RSS.
The table shows medians with the spread [min-max] and the ratios vkx3d / view3dscene and
vkx3d / floor: the ratio of the wall-time medians, in brackets the lowest and highest ratio of
one run to its pair (run i of one program against run i of the other, side by side in time),
and the CPU-time ratio. All at 4x MSAA. After it, issue 25's targets, each with a "met"
column: the ratios, the parse + flatten times, peak RSS, and the rate and RSS of a batch of
10,000 course scenes, and of 10,000 with a 100k-triangle mesh among them (each run once: they
take minutes). With --rss-curve PNG, that batch is run
once more, sampled as it goes (bench/rss_curve.py), and its resident set is plotted against
the scenes written (`make bench` writes docs/batch_rss.png and its CSV).

--scaling prints vkx3d's end-to-end time (and the floor's, given the same mesh) against the
triangle count (1k ... 4M at 600x400) and against the resolution (a 100k-triangle mesh at
600x400, 1920x1080, 3840x2160).

view3dscene needs an X server: an Xvfb is started once, before any timing, when one is needed.
--quick (for the test suite) runs vkx3d alone on mineiro, once, and prints the same table.
Standard library only, but for the plot (python3-matplotlib).
"""
import argparse
import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time

import rss_curve

# vkx3d --stats phases (README, Phase times), in the order they happen.
PHASES = ["parse", "flatten", "device", "pipelines", "upload", "first-frame", "later-frames",
          "readback", "png", "wall"]

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
REFS = os.path.normpath(os.path.join(ROOT, "..", "shared", "refs", "scenes"))


class Run:
    def __init__(self, wall, cpu, rss_mb, phases=None):
        self.wall, self.cpu, self.rss_mb = wall, cpu, rss_mb
        self.phases = phases or {}  # vkx3d --stats: phase -> milliseconds


STATS_LINE = re.compile(r"^vkx3d: stats: (\S+) ([0-9.]+) ms (.*)$")


def phase_times(stderr):
    """vkx3d --stats lines -> {phase: ms}: a phase's `total` line where there is one (a batch),
    else the sum of its per-scene lines."""
    totals, sums = {}, {}
    for line in stderr.splitlines():
        m = STATS_LINE.match(line)
        if not m:
            continue
        phase, ms, scope = m.group(1), float(m.group(2)), m.group(3)
        if scope == "total":
            totals[phase] = ms
        else:
            sums[phase] = sums.get(phase, 0.0) + ms
    sums.update(totals)
    return sums


def run_one(argv, cwd, env, timeout):
    """One process: wall seconds, CPU seconds, peak RSS in MB; raises on a failure."""
    start = time.monotonic()
    proc = subprocess.Popen(argv, cwd=cwd, env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE)
    # wait4 reports the process's own rusage; stderr is read after it ends (it is small).
    deadline = start + timeout
    while True:
        pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
        if pid:
            break
        if time.monotonic() > deadline:
            proc.kill()
            os.wait4(proc.pid, 0)
            raise RuntimeError("timed out after %d s: %s" % (timeout, " ".join(argv)))
        time.sleep(0.002)
    wall = time.monotonic() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    err = proc.stderr.read().decode(errors="replace")
    proc.stderr.close()
    if proc.returncode != 0:
        raise RuntimeError("exit %d: %s\n%s" % (proc.returncode, " ".join(argv), err[-2000:]))
    return Run(wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024.0, phase_times(err))


def run_all(commands, cwd, env, timeout):
    """Several processes one after another (view3dscene's batch): summed times, largest RSS."""
    runs = [run_one(c, cwd, env, timeout) for c in commands]
    phases = {}
    for r in runs:
        for k, v in r.phases.items():
            phases[k] = phases.get(k, 0.0) + v
    return Run(sum(r.wall for r in runs), sum(r.cpu for r in runs), max(r.rss_mb for r in runs), phases)


def pair_spread(runs, others):
    """The lowest and highest wall-time ratio of run i to its pair, run i of the other program."""
    ratios = [a.wall / b.wall for a, b in zip(runs, others)]
    return min(ratios), max(ratios)


# Issue 25's targets: (what, case, how it is measured, at most / at least, the target).
TARGETS = [
    ("1M triangles at 1920x1080, vkx3d / floor", "mesh1m", "floor", "<=", 1.2),
    ("4M triangles at 600x400, vkx3d / floor", "mesh4m", "floor", "<=", 1.5),
    ("mineiro 600x400, vkx3d / floor", "mineiro", "floor", "<=", 1.0),
    ("coelho 600x400, vkx3d / view3dscene", "coelho", "view3dscene", "<=", 0.18),
    ("coelho 600x400, vkx3d / floor", "coelho", "floor", "<=", 1.1),
    ("parse + flatten, coelho (ms)", "coelho", "parse+flatten", "<=", 25.0),
    ("parse + flatten, 1M grid (ms)", "mesh1m", "parse+flatten", "<=", 300.0),
    ("peak RSS 1M, vkx3d / floor", "mesh1m", "rss/floor", "<=", 1.2),
    ("10,000 course scenes in one batch, 300x200 (scenes/s)", "batch10k", "rate", ">=", 150.0),
    ("peak RSS after 10,000 / after 100 scenes", "batch10k", "rss/first 100", "<=", 1.2),
    ("the same with a 100k mesh every 49th scene: peak RSS after 10,000 / after 100", "batch10k-mix",
     "rss/first 100", "<=", 1.2),
]


def print_targets(figures):
    """The targets table: each figure measured now (a ratio of medians) and whether it is met."""
    print("\nTargets (issue 25):\n")
    print("| target | measured | wanted | met |")
    print("| --- | --- | --- | --- |")
    for what, case, how, sense, wanted in TARGETS:
        value = None
        if case in figures:
            med, results, phases = figures[case]
            vk = med.get("vkx3d")
            if vk and how in ("floor", "view3dscene") and how in med:
                value = vk.wall / med[how].wall
            elif how == "parse+flatten" and phases:
                value = phases["parse+flatten"]
            elif vk and how == "rss/floor" and "floor" in med:
                value = vk.rss_mb / med["floor"].rss_mb
            elif vk and how == "rate":
                value = 10000 / vk.wall
            elif vk and how == "rss/first 100" and "vkx3d, first 100" in med:
                value = vk.rss_mb / med["vkx3d, first 100"].rss_mb
        if value is None:
            print("| %s | not measured | %s %g | — |" % (what, sense, wanted))
            continue
        met = value <= wanted if sense == "<=" else value >= wanted
        print("| %s | %.2f | %s %g | %s |" % (what, value, sense, wanted, "yes" if met else "no"))


class Bench:
    def __init__(self, args):
        self.args = args
        self.work = args.work or tempfile.mkdtemp(prefix="vkx3d-bench-")
        os.makedirs(self.work, exist_ok=True)
        self.vkx3d = os.path.abspath(args.vkx3d)
        self.floor = os.path.abspath(args.floor) if args.floor else ""
        self.view3dscene = shutil.which("view3dscene") if not args.quick else None
        self.env = dict(os.environ)
        self.xvfb = None

    def start_xvfb(self):
        if self.xvfb or not self.view3dscene:
            return
        read, write = os.pipe()
        self.xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1920x1200x24",
                                      "-nolisten", "tcp"], pass_fds=(write,),
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write)
        display = b""
        while not display.endswith(b"\n"):
            chunk = os.read(read, 16)
            if not chunk:
                raise RuntimeError("Xvfb did not start")
            display += chunk
        os.close(read)
        self.env["DISPLAY"] = ":" + display.decode().strip()

    def stop(self):
        if self.xvfb:
            self.xvfb.send_signal(signal.SIGTERM)
            self.xvfb.wait()

    def path(self, *names):
        p = os.path.join(self.work, *names)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        return p

    def generated(self, kind, count):
        """bench/make_mesh.py's files, made once per work folder."""
        if kind == "grid":
            x3d, raw = self.path("gen", "grid_%d.x3d" % count), self.path("gen", "grid_%d.raw" % count)
            if not os.path.exists(raw):
                subprocess.run([sys.executable, os.path.join(HERE, "make_mesh.py"), "grid", str(count), x3d, raw],
                               check=True, stdout=subprocess.DEVNULL)
            return x3d, raw
        x3d = self.path("gen", "uses_%d.x3d" % count)
        mesh, raw = self.path("gen", "uses_%d_mesh.x3d" % count), self.path("gen", "uses_%d_mesh.raw" % count)
        if not os.path.exists(raw):
            subprocess.run([sys.executable, os.path.join(HERE, "make_mesh.py"), "uses", str(count), x3d, mesh, raw],
                           check=True, stdout=subprocess.DEVNULL)
        return x3d, mesh, raw

    # Per program: a function of the run's output folder giving the list of commands.
    def vk(self, scene, w, h, *extra):
        return lambda out: [[self.vkx3d, "--offscreen", "--quiet", "--stats", "--msaa", "4",
                             "--size", "%dx%d" % (w, h), *extra, scene, os.path.join(out, "out.png")]]

    def v3d(self, scene, w, h):
        return lambda out: [[self.view3dscene, scene, "--geometry", "%dx%d" % (w, h), "--anti-alias", "4",
                             "--screenshot", "0", os.path.join(out, "out.png")]]

    def fl(self, w, h, tris=None, raw=None):
        mesh = ["--obj-raw", raw] if raw else ["--tris", str(tris)]
        return lambda out: [[self.floor, *mesh, "--width", str(w), "--height", str(h), "--msaa", "4",
                             "--png", os.path.join(out, "out.png")]]

    def cases(self):
        """name -> (description, {program: commands(out)}, unit, count): count items per run
        (frames, scenes) for the per-second column."""
        mineiro = os.path.join(REFS, "mineiro", "mineiro.x3d")
        coelho = os.path.join(REFS, "coelho", "coelho.x3d")
        onda = os.path.join(REFS, "onda", "onda.x3d")
        c = {}
        c["mineiro"] = ("mineiro 600x400", {"vkx3d": self.vk(mineiro, 600, 400),
                                           "view3dscene": self.v3d(mineiro, 600, 400),
                                           "floor": self.fl(600, 400, tris=1)}, "", 1)
        if self.args.quick:
            return c
        c["coelho"] = ("coelho (69,451 triangles) 600x400",
                       {"vkx3d": self.vk(coelho, 600, 400), "view3dscene": self.v3d(coelho, 600, 400),
                        "floor": self.fl(600, 400, tris=69451)}, "", 1)
        grid, grid_raw = self.generated("grid", 1000000)
        c["mesh1m"] = ("IndexedFaceSet 1M triangles 1920x1080",
                       {"vkx3d": self.vk(grid, 1920, 1080), "view3dscene": self.v3d(grid, 1920, 1080),
                        "floor": self.fl(1920, 1080, raw=grid_raw)}, "", 1)
        grid4m, grid4m_raw = self.generated("grid", 4000000)
        c["mesh4m"] = ("IndexedFaceSet 4M triangles 600x400",
                       {"vkx3d": self.vk(grid4m, 600, 400), "floor": self.fl(600, 400, raw=grid4m_raw)}, "", 1)

        def onda_v3d(out):
            return [[self.view3dscene, onda, "--geometry", "300x200", "--anti-alias", "4",
                     "--screenshot-range", "0", "0.25", "120", os.path.join(out, "out_%d.png")]]
        # vkx3d's --fps 480 renders t = 0 ... 0.248 s; both re-flatten every frame (onda moves).
        c["sequence"] = ("onda sequence, 120 frames 300x200",
                         {"vkx3d": lambda out: [[self.vkx3d, "--offscreen", "--quiet", "--msaa", "4", "--size",
                                                 "300x200", "--frames", "120", "--fps", "480", onda,
                                                 os.path.join(out, "out_%04d.png")]],
                          "view3dscene": onda_v3d}, "frames/s", 120)
        scenes = sorted(os.path.join(REFS, d, d + ".x3d") for d in os.listdir(REFS)
                        if os.path.exists(os.path.join(REFS, d, d + ".x3d")))
        listing = self.path("batch.list")
        with open(listing, "w") as f:
            for s in scenes:
                f.write('"%s" "%s"\n' % (s, os.path.basename(s)[:-4] + ".png"))

        def batch_vk(out):
            # The LIST's outputs are relative to its folder: one LIST per output folder.
            own = os.path.join(out, "batch.list")
            shutil.copy(listing, own)
            return [[self.vkx3d, "--offscreen", "--quiet", "--msaa", "4", "--size", "300x200", "--batch", own]]

        def batch_v3d(out):
            return [[self.view3dscene, s, "--geometry", "300x200", "--anti-alias", "4", "--screenshot", "0",
                     os.path.join(out, os.path.basename(s)[:-4] + ".png")] for s in scenes]
        c["batch"] = ("batch of %d scenes 300x200" % len(scenes), {"vkx3d": batch_vk, "view3dscene": batch_v3d},
                      "scenes/s", len(scenes))

        def big_batch(count, cycle=scenes):
            def commands(out):
                own = os.path.join(out, "batch.list")
                with open(own, "w") as f:
                    for i in range(count):
                        s = cycle[i % len(cycle)]
                        f.write('"%s" "%05d_%s"\n' % (s, i, os.path.basename(s)[:-4] + ".png"))
                return [[self.vkx3d, "--offscreen", "--quiet", "--msaa", "4", "--size", "300x200", "--batch", own]]
            return commands
        # The same batch at 100 and at 10,000 scenes: the rate, and whether RSS stays flat.
        c["batch10k"] = ("batch of 10,000 course scenes 300x200",
                         {"vkx3d": big_batch(10000), "vkx3d, first 100": big_batch(100)}, "scenes/s", 10000)
        # And with a 100,000-triangle mesh after each pass over the 48 scenes (every 49th
        # scene): its meshes must be freed before the next scene, or RSS climbs.
        mix = scenes + [self.generated("grid", 100000)[0]]
        c["batch10k-mix"] = ("batch of 10,000: the course scenes and a 100k mesh 300x200",
                             {"vkx3d": big_batch(10000, mix), "vkx3d, first 100": big_batch(100, mix)},
                             "scenes/s", 10000)
        uses, uses_mesh, uses_raw = self.generated("uses", 20000)
        c["uses"] = ("20,000 USEs of one Box 600x400",
                     {"vkx3d": self.vk(uses, 600, 400), "view3dscene": self.v3d(uses, 600, 400),
                      "floor": self.fl(600, 400, raw=uses_raw)}, "", 1)
        c["uses-mesh"] = ("the same 240,000 triangles as one mesh 600x400",
                          {"vkx3d": self.vk(uses_mesh, 600, 400), "view3dscene": self.v3d(uses_mesh, 600, 400),
                           "floor": self.fl(600, 400, raw=uses_raw)}, "", 1)
        return c

    def measure(self, programs, runs):
        """{program: [Run]}, the programs alternating; None for a program that failed."""
        results = {p: [] for p in programs}
        failed = {}
        for i in range(runs + 1):  # run 0 is the untimed warm-up
            for name, commands in programs.items():
                if name in failed:
                    continue
                out = self.path("out", name, str(i), "x")[:-2]
                shutil.rmtree(out, ignore_errors=True)
                os.makedirs(out)
                try:
                    r = run_all(commands(out), out, self.env, self.args.timeout)
                except RuntimeError as e:
                    failed[name] = str(e)
                    print("bench: %s failed: %s" % (name, e), file=sys.stderr)
                    continue
                if i > 0:
                    results[name].append(r)
                shutil.rmtree(out, ignore_errors=True)
        return {p: (results[p] if p not in failed else None) for p in programs}

    def plot_rss_curve(self, commands, first100):
        out = self.path("out", "rss-curve", "x")[:-2]
        shutil.rmtree(out, ignore_errors=True)
        os.makedirs(out)
        [argv] = commands(out)
        samples = rss_curve.sample(argv, out, self.env, timeout=self.args.timeout)
        shutil.rmtree(out, ignore_errors=True)
        path = self.args.rss_curve
        rss_curve.write_csv(samples, os.path.splitext(path)[0] + ".csv")
        peak = max(r for _, _, r in samples)
        title = "vkx3d --batch of 10,000 course scenes at 300x200 (%s)" % time.strftime("%Y-%m-%d")
        drawn = rss_curve.plot(samples, path, title, first100.rss_mb if first100 else None)
        print("bench: RSS curve: %d samples, %.0f MB after %d scenes, %.0f MB at the end (peak %.0f): %s" % (
            len(samples), next((r for _, n, r in samples if n >= 100), samples[0][2]), 100,
            samples[-1][2], peak, path if drawn else "not drawn (no matplotlib: apt-get install python3-matplotlib)"),
            file=sys.stderr)

    def available(self, programs):
        keep = {}
        for name, commands in programs.items():
            if name == "view3dscene" and not self.view3dscene:
                continue
            if name == "floor" and not (self.floor and os.path.exists(self.floor)):
                continue
            keep[name] = commands
        return keep

    def table(self):
        cases = self.cases()
        wanted = self.args.cases.split(",") if self.args.cases else list(cases)
        print("| case | program | wall (s) [min-max] | CPU (s) | peak RSS (MB) | per second | vkx3d / view3dscene "
              "[pairs] (CPU) | vkx3d / floor [pairs] (CPU) |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- |")
        phase_rows = []  # (case, {phase: median ms}) of vkx3d's single pictures
        figures = {}  # case -> (medians, runs) for the targets
        for key in wanted:
            desc, programs, unit, count = cases[key]
            programs = self.available(programs)
            if "view3dscene" in programs:
                self.start_xvfb()
            results = self.measure(programs, 1 if key.startswith("batch10k") else self.args.runs)
            med = {}
            for name, runs in results.items():
                if runs:
                    med[name] = Run(statistics.median(r.wall for r in runs), statistics.median(r.cpu for r in runs),
                                    statistics.median(r.rss_mb for r in runs))
            vk_runs = results.get("vkx3d") or []
            phases = {}
            if vk_runs and all("parse" in r.phases for r in vk_runs):
                phases = {p: statistics.median(r.phases.get(p, 0.0) for r in vk_runs) for p in PHASES}
                phases["parse+flatten"] = statistics.median(
                    r.phases.get("parse", 0.0) + r.phases.get("flatten", 0.0) for r in vk_runs)
                phase_rows.append((desc, phases))
            figures[key] = (med, results, phases)
            if key == "batch10k" and self.args.rss_curve and "vkx3d" in med:
                self.plot_rss_curve(programs["vkx3d"], med.get("vkx3d, first 100"))

            def ratio(other):
                if "vkx3d" not in med or other not in med:
                    return "—"
                low, high = pair_spread(results["vkx3d"], results[other])
                return "%.2f [%.2f-%.2f] (%.2f)" % (med["vkx3d"].wall / med[other].wall, low, high,
                                                    med["vkx3d"].cpu / med[other].cpu)
            for name in programs:
                m = med.get(name)
                if not m:
                    print("| %s | %s | failed | | | | | |" % (desc, name))
                    continue
                walls = [r.wall for r in results[name]]
                items = 100 if name.endswith("first 100") else count
                rate = "%.1f %s" % (items / m.wall, unit) if unit else ""
                first = name == "vkx3d"
                print("| %s | %s | %.3f [%.3f-%.3f] | %.3f | %.0f | %s | %s | %s |" % (
                    desc, name, m.wall, min(walls), max(walls), m.cpu, m.rss_mb, rate,
                    ratio("view3dscene") if first else "", ratio("floor") if first else ""))
            sys.stdout.flush()
        if phase_rows:
            # Each phase's median over the runs (so the column sums need not be the wall median);
            # parse+flatten is the median of the per-run sums.
            columns = ["parse", "flatten", "parse+flatten"] + [p for p in PHASES[2:] if p != "later-frames"]
            print("\nvkx3d --stats, median ms per run (the device starts on a thread during parse and flatten):\n")
            print("| case | " + " | ".join(columns) + " |")
            print("| --- |" + " --- |" * len(columns))
            for desc, phases in phase_rows:
                print("| %s | %s |" % (desc, " | ".join("%.1f" % phases[c] for c in columns)))
        print_targets(figures)

    def scaling(self):
        runs = max(1, self.args.runs)
        print("\n| triangles | resolution | vkx3d wall (s) | vkx3d CPU (s) | vkx3d RSS (MB) | floor wall (s) | "
              "floor CPU (s) | vkx3d / floor |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- |")
        points = [(n, 600, 400) for n in (1000, 10000, 100000, 1000000, 4000000)]
        points += [(100000, 1920, 1080), (100000, 3840, 2160)]
        for n, w, h in points:
            x3d, raw = self.generated("grid", n)
            programs = self.available({"vkx3d": self.vk(x3d, w, h), "floor": self.fl(w, h, raw=raw)})
            res = self.measure(programs, runs)
            vk = res.get("vkx3d")
            fl = res.get("floor")
            vw = statistics.median(r.wall for r in vk) if vk else float("nan")
            vc = statistics.median(r.cpu for r in vk) if vk else float("nan")
            vr = statistics.median(r.rss_mb for r in vk) if vk else float("nan")
            fw = statistics.median(r.wall for r in fl) if fl else float("nan")
            fc = statistics.median(r.cpu for r in fl) if fl else float("nan")
            print("| %s | %dx%d | %.3f | %.3f | %.0f | %s | %s | %s |" % (
                format(n, ","), w, h, vw, vc, vr, "%.3f" % fw if fl else "—", "%.3f" % fc if fl else "—",
                "%.2f (%.2f)" % (vw / fw, vc / fc) if fl else "—"))
            sys.stdout.flush()


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--cases", default="",
                   help="comma-separated: mineiro,coelho,mesh1m,mesh4m,sequence,batch,batch10k,batch10k-mix,uses,uses-mesh")
    p.add_argument("--scaling", action="store_true", help="the scaling tables instead of the cases")
    p.add_argument("--quick", action="store_true", help="vkx3d on mineiro once (a test of the driver)")
    p.add_argument("--vkx3d", default=os.path.join(ROOT, "build", "vkx3d"))
    p.add_argument("--floor", default=os.path.join(ROOT, "build", "floor", "floor"))
    p.add_argument("--work", default="", help="folder for generated scenes and outputs (default: a temporary one)")
    p.add_argument("--timeout", type=int, default=300, help="seconds per process")
    p.add_argument("--rss-curve", default="", metavar="PNG",
                   help="plot the 10,000-scene batch's resident set against the scenes written (and PNG's .csv)")
    args = p.parse_args()
    if args.quick:
        args.runs, args.floor = 1, ""
    bench = Bench(args)
    try:
        if args.scaling:
            bench.scaling()
        else:
            bench.table()
    finally:
        bench.stop()
        if not args.work:
            shutil.rmtree(bench.work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
