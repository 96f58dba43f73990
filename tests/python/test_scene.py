"""vkx3d.Scene: get and set, time, probe, viewpoints, diagnostics, errors, diff."""
import json
import pathlib
import os
import subprocess
import sys
import warnings

import numpy as np
import pytest

import vkx3d
from conftest import run_cli
from scenes import TURNING, quad_at

W, H = 80, 60


def changed_pixels(a, b):
    return np.any(a != b, axis=2)


def test_set_diffuse_color_changes_exactly_the_quad(renderer):
    scene = vkx3d.loads(quad_at(4))
    before = renderer.render(scene, width=W, height=H)
    _, depth = renderer.render(scene, width=W, height=H, depth=True)
    scene.set("Paint", "diffuseColor", (0.1, 0.3, 1.0))
    after = renderer.render(scene, width=W, height=H)
    changed = changed_pixels(before, after)
    quad = np.isfinite(depth)
    assert np.array_equal(changed[quad], np.ones(quad.sum(), bool)), "every pixel of the quad"
    # MSAA edges mix the quad into sky pixels of the depth image's sample 0: only those may
    # change outside it.
    edge = changed & ~quad
    assert edge.sum() <= 2 * (W + H), edge.sum()
    centre = after[H // 2, W // 2].astype(int)
    assert centre[2] > centre[0], "blue now"
    assert scene.get("Paint", "diffuseColor") == pytest.approx((0.1, 0.3, 1.0), abs=1e-6)


def test_set_translation_moves_the_quad(renderer):
    scene = vkx3d.loads(quad_at(6))
    _, before = renderer.render(scene, width=W, height=H, depth=True)
    scene.set("Mover", "translation", np.array([1.5, 0.0, -6.0]))
    _, after = renderer.render(scene, width=W, height=H, depth=True)
    cols_before = np.nonzero(np.isfinite(before[H // 2]))[0]
    cols_after = np.nonzero(np.isfinite(after[H // 2]))[0]
    assert cols_after.mean() > cols_before.mean() + 5, "moved right"
    assert len(cols_after) == pytest.approx(len(cols_before), abs=1), "same size"
    assert np.isfinite(after).sum() == pytest.approx(np.isfinite(before).sum(), rel=0.05)


def test_set_an_mf_point_list_from_numpy(renderer):
    scene = vkx3d.loads(quad_at(5))
    points = scene.get("Corners", "point")
    assert isinstance(points, np.ndarray) and points.shape == (4, 3)
    smaller = points * 0.5
    scene.set("Corners", "point", smaller)
    np.testing.assert_allclose(scene.get("Corners", "point"), smaller)
    _, depth = renderer.render(scene, width=W, height=H, depth=True)
    full = np.isfinite(renderer.render(vkx3d.loads(quad_at(5)), width=W, height=H, depth=True)[1]).sum()
    assert np.isfinite(depth).sum() == pytest.approx(full / 4, rel=0.15), "half the side, a quarter the area"


def test_get_returns_python_and_numpy_values():
    scene = vkx3d.loads(TURNING)
    assert scene.get("Clock", "loop") is True
    assert scene.get("Clock", "cycleInterval") == 4.0
    # The interpolator's value at t = 0 (the ROUTE has run), not the file's default rotation.
    assert scene.get("Spin", "rotation") == (0.0, 1.0, 0.0, 0.0)
    keys = scene.get("Turn", "keyValue")
    assert keys.shape == (2, 4)
    assert scene.get("Turn", "key").shape == (2,)
    scene.set("Clock", "loop", False)
    assert scene.get("Clock", "loop") is False


def test_set_and_get_errors_say_what_is_wrong():
    scene = vkx3d.loads(TURNING)
    with pytest.raises(vkx3d.SceneError, match="no node is named 'Nobody'"):
        scene.get("Nobody", "x")
    with pytest.raises(vkx3d.SceneError, match="has no field 'colour'"):
        scene.set("Paint", "colour", (1, 0, 0))
    with pytest.raises(ValueError, match="takes 3 numbers"):
        scene.set("Paint", "diffuseColor", (1, 0))
    with pytest.raises(ValueError, match="set from True or False"):
        scene.set("Clock", "loop", "yes")
    with pytest.raises(ValueError, match="inf or nan"):
        scene.set("Spin", "translation", (0, np.nan, 0))
    assert scene.get("Paint", "diffuseColor") == pytest.approx((0.9, 0.4, 0.1), abs=1e-6), "unchanged"


def test_at_moves_the_animation_and_render_time_matches(renderer):
    scene = vkx3d.loads(TURNING)
    assert scene.animates and scene.time == 0.0
    still = renderer.render(scene, width=W, height=H)
    turned = renderer.render(scene.at(1.5), width=W, height=H)
    assert scene.time == 1.5
    assert not np.array_equal(still, turned)
    assert np.array_equal(renderer.render(vkx3d.loads(TURNING), width=W, height=H, time=1.5), turned)
    assert np.array_equal(renderer.render(scene, width=W, height=H, time=0), still)


def test_probe_has_the_command_lines_keys(renderer, cli, tmp_path):
    path = tmp_path / "quad.x3d"
    path.write_text(quad_at(5))
    out = run_cli(cli, "--offscreen", "--quiet", "--device", "llvmpipe", "--size", f"{W}x{H}",
                  "--probe", f"{W // 2},{H // 2}", "--probe-json", path, tmp_path / "out.png")
    expected = json.loads(out.stdout)[0]
    got = vkx3d.load(path).probe(W // 2, H // 2, width=W, height=H)
    assert set(got) == set(expected)
    assert got["hit"] is True
    assert got["rendered"] == expected["rendered"]
    with pytest.raises(ValueError, match="outside"):
        vkx3d.load(path).probe(W, 0, width=W, height=H)
    with pytest.raises(ValueError, match="depth"):
        vkx3d.load(path).probe(1, 1, width=W, height=H, depth=True)


def test_viewpoints_and_repr_png():
    scene = vkx3d.loads(quad_at(5))
    assert scene.viewpoints == ["Front", "Far away"]
    png = scene._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_missing_file_is_file_not_found():
    with pytest.raises(FileNotFoundError):
        vkx3d.load("/no/such/scene.x3d")
    with pytest.raises(FileNotFoundError):
        vkx3d.render("/no/such/scene.x3d")


def test_a_broken_scene_is_a_scene_error_with_its_place(tmp_path):
    path = tmp_path / "broken.x3d"
    path.write_text("<X3D><Scene>\n<Shape><Box size='1 2'/></Shape>\n<Transform>\n</Scene></X3D>\n")
    with pytest.raises(vkx3d.SceneError) as caught:
        vkx3d.load(path)
    error = caught.value
    assert isinstance(error, ValueError)
    assert error.file == str(path) and error.line >= 1
    assert error.diagnostics and all(isinstance(d, vkx3d.Diagnostic) for d in error.diagnostics)
    assert f"{path}:{error.line}: error:" in str(error)


def test_limits_and_root_reach_the_loader(tmp_path):
    with pytest.raises(vkx3d.SceneError, match="triangles"):
        vkx3d.loads(TURNING, max_triangles=4)
    inner = tmp_path / "inner"
    inner.mkdir()
    (tmp_path / "box.x3d").write_text("<X3D><Scene><Shape><Box/></Shape></Scene></X3D>")
    with pytest.warns(vkx3d.SceneWarning, match="outside"):
        vkx3d.loads("<X3D><Scene><Inline url='\"../box.x3d\"'/></Scene></X3D>", base_dir=inner, root=inner)


LATCH = pathlib.Path(__file__).resolve().parents[2] / "scenes" / "event_latch.x3d"


def test_step_reaches_the_event_runtime():
    # A clock stops at 1.5 s and a TimeTrigger starts another, which slides the box: with the
    # default 1/60 s steps the stop is seen at 1.5 (the box half way out at 2.5), with 1 s
    # steps at 2 (a quarter of the way).
    assert vkx3d.load(LATCH, time=2.5).get("slider", "translation") == pytest.approx((1, 0, 0), abs=1e-4)
    assert vkx3d.load(LATCH, time=2.5, step=1).get("slider", "translation") == pytest.approx((0, 0, 0), abs=1e-4)
    assert vkx3d.load(LATCH).at(2.5).get("slider", "translation") == pytest.approx((1, 0, 0), abs=1e-4)
    with pytest.raises(ValueError, match="step must be from 0.0001 to 1 seconds"):
        vkx3d.load(LATCH, step=0)


def test_every_encoding_loads_to_the_same_picture(renderer, tmp_path):
    xml = ("<X3D><Scene><Viewpoint position='0 0 4'/><Shape><Appearance><Material diffuseColor='1 0 0'/>"
           "</Appearance><Box size='2 1 1'/></Shape></Scene></X3D>")
    classic = ("#X3D V4.0 utf8\nViewpoint { position 0 0 4 }\nShape { appearance Appearance { "
               "material Material { diffuseColor 1 0 0 } } geometry Box { size 2 1 1 } }\n")
    json_text = json.dumps({"X3D": {"Scene": {"-children": [
        {"Viewpoint": {"@position": [0, 0, 4]}},
        {"Shape": {"-appearance": {"Appearance": {"-material": {"Material": {"@diffuseColor": [1, 0, 0]}}}},
                   "-geometry": {"Box": {"@size": [2, 1, 1]}}}}]}}})
    expected = renderer.render(vkx3d.loads(xml), width=W, height=H)
    assert expected[H // 2, W // 2, 0] > 100, "the red box is in the middle"
    for text in (classic, json_text):
        assert np.array_equal(renderer.render(vkx3d.loads(text), width=W, height=H), expected)
    path = tmp_path / "box.wrl"
    path.write_text(classic.replace("#X3D V4.0 utf8", "#VRML V2.0 utf8"))
    assert np.array_equal(renderer.render(vkx3d.load(path), width=W, height=H), expected)


def test_a_classic_syntax_error_says_line_and_column():
    with pytest.raises(vkx3d.SceneError) as caught:
        vkx3d.loads("#X3D V3.3 utf8\nShape { geometry Box { size [ 1 2 3 }\n", name="lesson.x3dv")
    assert str(caught.value).startswith("lesson.x3dv:2:37: error: '}' inside a field value")
    assert (caught.value.diagnostics[0].line, caught.value.diagnostics[0].column) == (2, 37)


def test_loads_names_the_text_as_given():
    with pytest.raises(vkx3d.SceneError) as caught:
        vkx3d.loads("<X3D><Scene><Shape>", name="lesson.x3d")
    assert str(caught.value).startswith("lesson.x3d:1: error: malformed XML")


def test_warnings_go_to_python_warnings_with_file_and_line(tmp_path):
    path = tmp_path / "warned.x3d"
    path.write_text("<X3D><Scene>\n<Shape><Box shine='1'/></Shape>\n</Scene></X3D>\n")
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        scene = vkx3d.load(path)
    ours = [w for w in seen if issubclass(w.category, vkx3d.SceneWarning)]
    assert ours and "shine" in str(ours[0].message)
    assert ours[0].filename == str(path) and ours[0].lineno == 2
    assert any(d.severity == "warning" and d.line == 2 for d in scene.diagnostics)


def test_no_vulkan_driver_is_a_device_error_that_says_how_to_install_lavapipe():
    code = ("import vkx3d\n"
            "try:\n    vkx3d.Renderer()\n"
            "except vkx3d.DeviceError as e:\n    print('DeviceError:', e)\n")
    env = dict(os.environ, VK_ICD_FILENAMES="/nonexistent.json", VK_DRIVER_FILES="/nonexistent.json")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=60)
    assert "DeviceError:" in out.stdout, out.stdout + out.stderr
    assert "apt-get install mesa-vulkan-drivers" in out.stdout


def test_diff_gives_the_command_lines_numbers(renderer, cli, tmp_path):
    a = renderer.render(vkx3d.loads(quad_at(4)), width=W, height=H)
    b = renderer.render(vkx3d.loads(quad_at(5)), width=W, height=H)
    pa, pb = tmp_path / "a.png", tmp_path / "b.png"
    vkx3d.write_png(pa, a)
    vkx3d.write_png(pb, b)
    printed = run_cli(cli, "diff", pa, pb, check=False).stdout
    result = vkx3d.diff(a, b)
    assert result == vkx3d.diff(pa, pb)
    assert f"MAE        {result['mae']:.3f} levels" in printed, printed
    assert f"largest    {result['max']} levels" in printed, printed
    assert f"{result['share'] * 100:.3f}% of pixels" in printed, printed
    assert f"PSNR       {result['psnr']:.2f} dB" in printed, printed
    bias = "  ".join(f"{c} {v:+.3f}" for c, v in zip("RGB", result["bias"]))
    assert f"bias       {bias} levels" in printed, printed
    assert result["mae"] > 0 and result["share"] > 0 and len(result["bias"]) == 3
    same = vkx3d.diff(a, a.copy())
    assert same["mae"] == 0 and same["max"] == 0 and same["psnr"] == np.inf
    with pytest.raises(ValueError, match="differ in size"):
        vkx3d.diff(a, a[:10])
    with pytest.raises(ValueError, match="uint8"):
        vkx3d.diff(a.astype(np.float32), a)


def test_every_public_name_is_documented_and_typed():
    import inspect
    for name in vkx3d.__all__:
        thing = getattr(vkx3d, name)
        if callable(thing) and not isinstance(thing, type) or inspect.isclass(thing):
            assert inspect.getdoc(thing), f"vkx3d.{name} has no docstring"
        if inspect.isfunction(thing):
            hints = inspect.signature(thing)
            assert hints.return_annotation is not inspect.Signature.empty, f"vkx3d.{name} has no return type"
    for method in ("render", "get", "set", "at", "probe"):
        assert inspect.getdoc(getattr(vkx3d.Scene, method)), f"Scene.{method}"
    stubs = pathlib.Path(vkx3d.__file__).with_name("_vkx3d.pyi")
    assert stubs.is_file() and pathlib.Path(vkx3d.__file__).with_name("py.typed").is_file()
