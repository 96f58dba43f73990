"""Fixtures of the Python package's tests (run by `make test-python` in a fresh venv).

A render test never skips in CI (CI=true): no Vulkan device there fails. Elsewhere it skips,
loudly. VKX3D_BINARY names the command line the pictures are compared with; the course scenes
are read from ../shared/refs/scenes, as the C++ tests read them.
"""
import os
import pathlib
import subprocess
import sys

import pytest

import vkx3d

REPO = pathlib.Path(__file__).resolve().parents[2]
COURSE_SCENES = REPO.parent / "shared" / "refs" / "scenes"
IN_CI = os.environ.get("CI") == "true"


def _missing(what):
    if IN_CI:
        pytest.fail(f"{what} (CI must have it)")
    print(f"\nSKIPPED: {what}", file=sys.stderr)
    pytest.skip(what)


@pytest.fixture(scope="session")
def renderer():
    try:
        made = vkx3d.Renderer(device="llvmpipe")
    except vkx3d.DeviceError as e:
        _missing(f"no Vulkan device: {e}")
    yield made
    made.close()


@pytest.fixture(scope="session")
def cli():
    binary = os.environ.get("VKX3D_BINARY", str(REPO / "build" / "vkx3d"))
    if not os.access(binary, os.X_OK):
        _missing(f"no vkx3d binary at {binary} (set VKX3D_BINARY)")
    return binary


@pytest.fixture(scope="session")
def course_scenes():
    if not COURSE_SCENES.is_dir():
        _missing(f"no course scenes in {COURSE_SCENES}")
    scenes = sorted(COURSE_SCENES.glob("*/*.x3d"))
    assert len(scenes) == 48, f"expected the 48 course scenes, found {len(scenes)}"
    return scenes


def run_cli(cli, *args, check=True):
    return subprocess.run([cli, *map(str, args)], capture_output=True, text=True, check=check)
