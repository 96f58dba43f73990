"""The RSS curve of a long batch (issue 25): one `vkx3d --batch` run sampled as it goes.

Every INTERVAL seconds it reads the process's resident set (VmRSS in /proc/PID/status) and
counts the PNGs written so far, so the curve's x axis is scenes done, not time. A batch
whose memory grows with its length shows a rising line; a flat one is what `make bench`
expects. The plot is drawn with Debian's python3-matplotlib (`make bench` installs it); the
samples are written as CSV beside it so the figure can be checked or redrawn.
"""
import os
import subprocess
import time


def resident_mb(pid):
    """The process's resident set now, in MB; None once it has gone."""
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        return None
    return None


def pictures_written(folder):
    """Whole pictures in `folder` (a picture being written is still OUT.tmpPID)."""
    with os.scandir(folder) as entries:
        return sum(1 for e in entries if e.name.endswith(".png"))


def sample(argv, folder, env, interval=0.1, timeout=600):
    """Runs argv in `folder`; [(seconds, pictures written, RSS MB)] until it ends."""
    start = time.monotonic()
    proc = subprocess.Popen(argv, cwd=folder, env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    samples = []
    while proc.poll() is None:
        rss = resident_mb(proc.pid)
        if rss:  # None once it has gone, 0 before its exec is done
            samples.append((time.monotonic() - start, pictures_written(folder), rss))
        if time.monotonic() - start > timeout:
            proc.kill()
            proc.wait()
            raise RuntimeError("timed out after %d s: %s" % (timeout, " ".join(argv)))
        time.sleep(interval)
    if proc.returncode != 0:
        raise RuntimeError("exit %d: %s" % (proc.returncode, " ".join(argv)))
    return samples


def write_csv(samples, path):
    with open(path, "w") as f:
        f.write("seconds,scenes,rss_mb\n")
        for t, n, rss in samples:
            f.write("%.3f,%d,%.1f\n" % (t, n, rss))


def plot(samples, path, title, first100_mb=None, limit_ratio=1.2):
    """The curve as a PNG; False (and nothing written) without matplotlib."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    scenes = [n for _, n, _ in samples]
    rss = [r for _, _, r in samples]
    fig, ax = plt.subplots(figsize=(8, 4), dpi=100)
    ax.plot(scenes, rss, color="#1f5fa8", linewidth=1.2, label="vkx3d resident set")
    if first100_mb:
        ax.axhline(first100_mb, color="#666666", linestyle="--", linewidth=1,
                   label="peak of a 100-scene batch (%.0f MB)" % first100_mb)
        ax.axhline(first100_mb * limit_ratio, color="#b03030", linestyle=":", linewidth=1,
                   label="%.1fx that: the target's limit" % limit_ratio)
    ax.set_xlabel("scenes written")
    ax.set_ylabel("resident set (MB)")
    ax.set_ylim(0, max(rss + [first100_mb * limit_ratio if first100_mb else 0]) * 1.15)
    ax.set_xlim(0, max(scenes) if scenes else 1)
    ax.set_title(title, fontsize=10)
    ax.grid(True, linewidth=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return True
