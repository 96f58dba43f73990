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
#   drag_sensors-input, key_sensors-input, anchor_side-input, anchor_linked-input (-flat),
#   and drag_sensors-still, key_sensors-still, anchor-still (-flat) with no input
#                       the stepped render.mjs with the pointer and keys of the window test's
#                       --script given to X_ITE after the first frame, one event and one frame
#                       of 1/60 s at a time: a drag is the button down at (X1, Y1), 8 moves to
#                       (X2, Y2) and up there, at pixel centres, as `--script drag` does; `type`
#                       and `key` press and release each key; `click` is down and up; `wait S`
#                       steps S s in frames of 1/60 s with real time between them, for the
#                       file an Anchor loads. key_sensors' FontStyles name the
#                       DejaVu file vkx3d uses (as make_text_refs.sh does), so the glyphs agree.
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
patch("frames: job.frames, settle: job.settle,", "frames: job.frames, settle: job.settle, input: job.input,")
# Window input (job.input: [["drag", x1, y1, x2, y2], ["type", "text"], ["key", "Enter"]]), as
# DOM events into X_ITE's surface (pointer) and element (keys).
patch("  if (job.frozen) {\n    const T = job.timeMs / 1000, N",
      "  if (job.frozen && job.input) {\n"
      "    const surface = Browser.getSurface()[0], box = surface.getBoundingClientRect();\n"
      "    const step = async () => { window.__clock += 1 / 60; window.__fps = 60; await nextFrame(); };\n"
      "    const mouse = (type, x, y) => surface.dispatchEvent(new MouseEvent(type, { clientX: box.left + x + 0.5,\n"
      "      clientY: box.top + y + 0.5, button: 0, buttons: type === 'mouseup' ? 0 : 1, bubbles: true, composed: true,\n"
      "      cancelable: true, view: window }));\n"
      "    const codes = { Enter: 13, Backspace: 8 };\n"
      "    const key = (type, k) => el.dispatchEvent(new KeyboardEvent(type, { key: k, bubbles: true, composed: true,\n"
      "      cancelable: true, keyCode: codes[k] || k.toUpperCase().charCodeAt(0), charCode: k.length === 1 ? k.charCodeAt(0) : 0 }));\n"
      "    for (const [what, ...a] of job.input) {\n"
      "      if (what === 'click') {\n"
      "        mouse('mousedown', a[0], a[1]); await step(); mouse('mouseup', a[0], a[1]); await step();\n"
      "      } else if (what === 'wait') {\n"
      "        for (let i = 0; i < a[0] * 60; i++) { await new Promise((r) => setTimeout(r, 10)); await step(); }\n"
      "      } else if (what === 'drag') {\n"
      "        mouse('mousedown', a[0], a[1]); await step();\n"
      "        for (let i = 1; i <= 8; i++) { mouse('mousemove', a[0] + i / 8 * (a[2] - a[0]), a[1] + i / 8 * (a[3] - a[1])); await step(); }\n"
      "        mouse('mouseup', a[2], a[3]); await step();\n"
      "      } else {\n"
      "        for (const k of what === 'type' ? [...a[0]] : [a[0]]) { key('keydown', k); await step(); key('keyup', k); await step(); }\n"
      "      }\n"
      "    }\n"
      "    for (let i = 0; i < 4; i++) await step();\n"
      "  }\n"
      "  if (job.frozen && !job.input) {\n    const T = job.timeMs / 1000, N")
open(sys.argv[2], "w").write(s)
PY
python3 - "$root/scenes" "$work" <<'PY'
import sys
scenes, work = sys.argv[1:]
text = open(scenes + "/key_sensors.x3d").read()
text = text.replace("<FontStyle ", "<FontStyle family='\"/fs/usr/share/fonts/truetype/dejavu/DejaVuSerif.ttf\"' ")
open(work + "/key_sensors.x3d", "w").write(text)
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
def input_jobs(scene, stem, size, steps, name="input"):  # at time 0, then the input
    return [{"scene": scene, "out": f"{refs}/{stem}-{name}{suffix}.png", "width": size[0], "height": size[1],
             "shading": shading, "time": 0, "frames": 1, "input": steps}
            for shading, suffix in (("PHONG", ""), ("FLAT", "-flat"))]
json.dump(input_jobs(f"{scenes}/drag_sensors.x3d", "drag_sensors", (320, 240),
                     [["drag", 87, 48, 150, 48], ["drag", 116, 149, 146, 149], ["drag", 200, 147, 250, 147]]) +
          input_jobs(f"{work}/key_sensors.x3d", "key_sensors", (400, 300), [["type", "hello"], ["key", "Enter"], ["type", "ok"]]) +
          input_jobs(f"{scenes}/anchor.x3d", "anchor_side", (320, 240), [["click", 225, 120], ["wait", 0.5]]) +
          input_jobs(f"{scenes}/anchor.x3d", "anchor_linked", (320, 240), [["click", 100, 130], ["wait", 0.5]]) +
          input_jobs(f"{scenes}/drag_sensors.x3d", "drag_sensors", (320, 240), [], "still") +
          input_jobs(f"{work}/key_sensors.x3d", "key_sensors", (400, 300), [], "still") +
          input_jobs(f"{scenes}/anchor.x3d", "anchor", (320, 240), [], "still"),
          open(f"{work}/input.json", "w"))
PY
cd "$xite"
node render.mjs --batch "$work/pinned.json" --option StraightenHorizon=false
cp "$work/render_stepped.mjs" "$xite/render_stepped.tmp.mjs"
trap 'rm -rf "$work" "$xite/render_stepped.tmp.mjs"' EXIT
node render_stepped.tmp.mjs --batch "$work/stepped.json" --option StraightenHorizon=false
node render_stepped.tmp.mjs --batch "$work/input.json" --option StraightenHorizon=false
