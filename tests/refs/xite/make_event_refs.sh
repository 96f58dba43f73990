#!/bin/sh
# The X_ITE references of the event scenes (300x200, PHONG and FLAT, at two times each), made
# with ../shared/tools/xite:
#   event_utilities@tT  render.mjs as it is: its --time pins X_ITE's clock at T, which is right
#                       for a scene whose picture at T does not depend on earlier events;
#   event_latch@tT, followers@tT, script_basics@tT, script_styles@tT, environment_sensors@tT
#                       a stepped render.mjs, patched here in a temporary copy: X_ITE's
#                       clock starts at 0 and moves in frames of 1/60 s to T (then one frame at T
#                       itself when T is between frames), as vkx3d's stepped runtime does; its
#                       frame rate is pinned as well (none at the first frame, 60 after), since
#                       X_ITE's dampers step by 1 / the real frame rate. One frame at the start
#                       ("frames": 1), not render.mjs's 4.
# Usage: tests/refs/xite/make_event_refs.sh XITE_DIR   (run from the repository root; XITE_DIR
# is a copy of ../shared/tools/xite where `npm ci` has run)
set -eu
xite=${1:?usage: $0 XITE_DIR}
root=$(pwd)
refs="$root/tests/refs/xite"
work=$(mktemp -d "$xite/events.XXXXXX")
trap 'rm -rf "$work"' EXIT
python3 - "$xite/render.mjs" "$work/render_stepped.mjs" <<'PY'
import sys
s = open(sys.argv[1]).read()
def patch(old, new):
    global s
    if old not in s:
        sys.exit("render.mjs has changed: cannot find " + repr(old))
    s = s.replace(old, new, 1)
patch("    const T = job.timeMs / 1000;\n    Browser.getCurrentTime = () => T;",
      "    window.__clock = 0;\n    Browser.getCurrentTime = () => window.__clock;\n"
      "    window.__fps = 1e12;\n    Browser.getCurrentFrameRate = () => window.__fps;\n"
      "    Object.defineProperty(Browser, \"currentFrameRate\", { get: () => window.__fps, configurable: true });")
patch("  for (let i = 0; i < Math.max(1, job.frames); i++) await nextFrame();",
      "  for (let i = 0; i < Math.max(1, job.frames); i++) await nextFrame();\n"
      "  if (job.frozen) {\n    const T = job.timeMs / 1000, N = Math.floor(T * 60 + 1e-9);\n    window.__fps = 60;\n"
      "    for (let k = 1; k <= N; k++) { window.__clock = k / 60; await nextFrame(); }\n"
      "    if (Math.abs(T - N / 60) > 1e-9) { window.__clock = T; await nextFrame(); }\n  }")
open(sys.argv[2], "w").write(s)
PY
python3 - "$root/scenes" "$refs" "$work" <<'PY'
import json, sys
scenes, refs, work = sys.argv[1:]
def jobs(scene, times, frames):  # a scene name, with its extension when it is not .x3d
    file, stem = (scene, scene.rsplit(".", 1)[0]) if "." in scene else (scene + ".x3d", scene)
    return [{"scene": f"{scenes}/{file}", "out": f"{refs}/{stem}{suffix}@t{t:g}.png", "width": 300,
             "height": 200, "shading": shading, "time": t, **frames}
            for shading, suffix in (("PHONG", ""), ("FLAT", "-flat")) for t in times]
json.dump(jobs("event_utilities", (1.5, 3.5), {}), open(f"{work}/pinned.json", "w"))
json.dump(jobs("event_latch", (0.5, 2.5), {"frames": 1}) + jobs("followers", (0.5, 1.7), {"frames": 1}) +
          jobs("script_basics", (1.5, 2.5), {"frames": 1}) + jobs("script_styles.x3dv", (1.4, 2.2), {"frames": 1}) +
          jobs("environment_sensors", (1, 3, 5), {"frames": 1}),
          open(f"{work}/stepped.json", "w"))
PY
cd "$xite"
node render.mjs --batch "$work/pinned.json" --option StraightenHorizon=false
cp "$work/render_stepped.mjs" "$xite/render_stepped.tmp.mjs"
trap 'rm -rf "$work" "$xite/render_stepped.tmp.mjs"' EXIT
node render_stepped.tmp.mjs --batch "$work/stepped.json" --option StraightenHorizon=false
