"""vkx3d.render and Renderer: the command line's pixels, every keyword, depth, alpha, threads."""
import threading

import numpy as np
import pytest

import vkx3d
from conftest import REPO, run_cli
from scenes import SPHERE, TURNING, quad_at

SIZE = (200, 150)  # width, height


def cli_picture(cli, tmp_path, scene, name, *options):
    out = tmp_path / f"{name}.png"
    run_cli(cli, "--offscreen", "--quiet", "--device", "llvmpipe", "--size", f"{SIZE[0]}x{SIZE[1]}",
            *options, scene, out)
    return vkx3d.read_png(out)


def test_lesson_scenes_match_the_command_line_in_every_shading(renderer, cli, course_scenes, tmp_path):
    # The command line renders all 48 x 3 in one batch; each Python picture must equal its PNG.
    lines = []
    for scene in course_scenes:
        for shading in vkx3d.SHADINGS:
            lines.append(f'"{scene}" "{tmp_path / f"{scene.stem}_{shading}.png"}" --shading {shading}')
    batch = tmp_path / "list.txt"
    batch.write_text("\n".join(lines) + "\n")
    run_cli(cli, "--offscreen", "--quiet", "--device", "llvmpipe", "--size", f"{SIZE[0]}x{SIZE[1]}",
            "--batch", batch)
    for scene in course_scenes:
        with _no_check():
            loaded = vkx3d.load(scene)
        for shading in vkx3d.SHADINGS:
            expected = vkx3d.read_png(tmp_path / f"{scene.stem}_{shading}.png")
            got = renderer.render(loaded, width=SIZE[0], height=SIZE[1], shading=shading)
            assert got.shape == (SIZE[1], SIZE[0], 3) and got.dtype == np.uint8
            assert np.array_equal(got, expected), f"{scene.stem} {shading}: differs from the command line"


class _no_check:
    """Warnings of course scenes are theirs; this test is about pixels."""

    def __enter__(self):
        import warnings
        self._catch = warnings.catch_warnings()
        self._catch.__enter__()
        warnings.simplefilter("ignore", vkx3d.SceneWarning)

    def __exit__(self, *exc):
        return self._catch.__exit__(*exc)


@pytest.mark.parametrize("text, keywords, options", [
    (TURNING, {"msaa": 1}, ["--msaa", "1"]),
    (TURNING, {"headlight": False}, ["--headlight", "off"]),
    (TURNING, {"time": 1.3}, ["--time", "1.3"]),
    (SPHERE, {"shading": "FLAT"}, ["--shading", "flat"]),  # a box is the same in flat and phong
    (SPHERE, {"shading": "gouraud"}, ["--shading", "gouraud"]),
])
def test_keywords_are_the_command_lines_options(renderer, cli, tmp_path, text, keywords, options):
    scene = tmp_path / "scene.x3d"
    scene.write_text(text)
    expected = cli_picture(cli, tmp_path, scene, "cli", *options)
    got = renderer.render(scene, width=SIZE[0], height=SIZE[1], **keywords)
    assert np.array_equal(got, expected)
    # ... and differ from the defaults, so the keyword reached the renderer (unless the device
    # lowered the MSAA level to the default's, which it then notes).
    lowered = any("MSAA" in note for note in renderer.notes)
    if not lowered:
        assert not np.array_equal(got, renderer.render(scene, width=SIZE[0], height=SIZE[1]))


def test_an_msaa_level_the_device_lacks_is_lowered_with_a_note(cli, tmp_path):
    with vkx3d.Renderer(device="llvmpipe") as own:
        scene = tmp_path / "turning.x3d"
        scene.write_text(TURNING)
        got = own.render(scene, width=SIZE[0], height=SIZE[1], msaa=8)
        assert np.array_equal(got, cli_picture(cli, tmp_path, scene, "cli", "--msaa", "8"))
        if own.notes:  # lavapipe offers 1x and 4x
            assert "offers no 8x MSAA" in own.notes[0]


def test_texture_filter_is_the_command_lines(renderer, cli, course_scenes, tmp_path):
    scene = next(s for s in course_scenes if s.stem == "textura")
    with _no_check():
        for name in vkx3d.TEXTURE_FILTERS:
            expected = cli_picture(cli, tmp_path, scene, name, "--texture-filter", name)
            assert np.array_equal(renderer.render(scene, width=SIZE[0], height=SIZE[1], texture_filter=name),
                                  expected), name


def test_module_render_and_scene_render_use_one_shared_renderer():
    scene = vkx3d.loads(TURNING)
    first = vkx3d.render(scene, width=64, height=48)
    assert np.array_equal(scene.render(width=64, height=48), first)
    assert vkx3d._default_renderer() is vkx3d._default_renderer()


def test_the_array_owns_the_readback_without_a_copy(renderer):
    image = renderer.render(vkx3d.loads(TURNING), width=64, height=48)
    assert image.flags["C_CONTIGUOUS"]
    assert not image.flags["OWNDATA"]  # the vector the library filled, kept by a capsule
    image[0, 0] = 7  # writable, and the caller's own
    assert tuple(image[0, 0]) == (7, 7, 7)


@pytest.mark.parametrize("ortho", [False, True])
@pytest.mark.parametrize("msaa", [1, 4])
def test_depth_is_the_view_distance(renderer, ortho, msaa):
    scene = vkx3d.loads(quad_at(7.25, ortho))
    color, depth = renderer.render(scene, width=80, height=60, msaa=msaa, depth=True)
    assert depth.shape == (60, 80) and depth.dtype == np.float32
    covered = np.isfinite(depth)
    assert depth[0, 0] == np.inf, "the corner is sky"
    assert 100 < covered.sum() < 80 * 60
    # float32 depth: ~1e-6 relative in perspective; orthographic is linear out to zFar = 1e5.
    np.testing.assert_allclose(depth[covered], 7.25, atol=2 * 1e5 * 2.0**-24 if ortho else 1e-4)
    # Perspective: the quad's half-size 1 at 7.25 covers tan(half angle) = 1/7.25 of the
    # half-height, whose angle is fieldOfView/2 = 0.4 (60 is the smaller side).
    if not ortho:
        rows = covered[:, 40].sum()
        expected = 60 * (1 / 7.25) / np.tan(0.4)
        assert abs(rows - expected) <= 1.5, (rows, expected)
    assert np.array_equal(color, renderer.render(scene, width=80, height=60, msaa=msaa))


def test_alpha_is_zero_where_nothing_is_drawn(renderer):
    scene = vkx3d.loads(quad_at(5))
    rgb = renderer.render(scene, width=80, height=60)
    rgba = renderer.render(scene, width=80, height=60, alpha=True)
    assert rgba.shape == (60, 80, 4)
    assert np.array_equal(rgba[:, :, :3], rgb)
    assert rgba[0, 0, 3] == 0 and rgba[30, 40, 3] == 255


def test_two_threads_with_their_own_renderers_give_the_sequential_pixels(renderer, course_scenes):
    with _no_check():
        scenes = [vkx3d.load(s) for s in course_scenes[:12]]
    expected = [renderer.render(s, width=160, height=120) for s in scenes]
    results = {}

    def work(part):
        with vkx3d.Renderer(device="llvmpipe") as own:
            results[part] = [own.render(s, width=160, height=120) for s in scenes[part::2]]

    threads = [threading.Thread(target=work, args=(p,)) for p in (0, 1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for part in (0, 1):
        for got, want in zip(results[part], expected[part::2]):
            assert np.array_equal(got, want)


def test_a_renderer_is_a_context_manager_and_closes(renderer):
    with vkx3d.Renderer(device="llvmpipe") as own:
        assert "llvmpipe" in own.device_name
        assert own.validation_messages == 0
    with pytest.raises(ValueError, match="closed"):
        own.render(vkx3d.loads(TURNING))


def test_validation_layer_is_clean(renderer):
    with vkx3d.Renderer(device="llvmpipe", validation=True) as checked:
        scene = vkx3d.loads(quad_at(3))
        checked.render(scene, width=64, height=48, depth=True, alpha=True)
        checked.render(scene, width=64, height=48, msaa=1, depth=True)
        assert checked.validation_messages == 0


@pytest.mark.parametrize("keywords, message", [
    ({"width": 0}, "width must be a positive integer"),
    ({"height": 2.5}, "height must be a positive integer"),
    ({"shading": "toon"}, "shading must be one of flat, gouraud, phong"),
    ({"msaa": 3}, "msaa must be 1, 2, 4 or 8"),
    ({"texture_filter": "nearest"}, "texture_filter must be one of"),
    ({"headlight": "on"}, "headlight must be True, False or None"),
    ({"alpha": 1}, "alpha must be True or False"),
    ({"time": "soon"}, "time must be a number"),
])
def test_bad_keywords_raise_value_error(renderer, keywords, message):
    with pytest.raises(ValueError, match=message):
        renderer.render(vkx3d.loads(TURNING), **keywords)


def test_an_image_too_large_for_the_device_is_a_device_error(renderer):
    with pytest.raises(vkx3d.DeviceError, match="outside 1.."):
        renderer.render(vkx3d.loads(TURNING), width=1 << 20, height=4)


def test_oit_is_the_command_lines(renderer, cli, tmp_path):
    scene = vkx3d.load(REPO / "scenes" / "oit.x3d")
    expected = cli_picture(cli, tmp_path, REPO / "scenes" / "oit.x3d", "oit", "--oit")
    got = renderer.render(scene, width=SIZE[0], height=SIZE[1], oit=True)
    assert np.array_equal(got, expected)
    assert not np.array_equal(renderer.render(scene, width=SIZE[0], height=SIZE[1]), expected)
    with pytest.raises(ValueError, match="oit must be True or False"):
        renderer.render(scene, oit="yes")


def test_tone_mapping_and_exposure_are_the_command_lines(renderer, cli, tmp_path):
    scene = vkx3d.load(REPO / "scenes" / "tone_mapping.x3d")
    for name in vkx3d.TONE_MAPPINGS:
        expected = cli_picture(cli, tmp_path, REPO / "scenes" / "tone_mapping.x3d", name,
                               "--tone-mapping", name, "--exposure", "1.5")
        got = renderer.render(scene, width=SIZE[0], height=SIZE[1], tone_mapping=name, exposure=1.5)
        assert np.array_equal(got, expected), name
    assert not np.array_equal(renderer.render(scene, width=SIZE[0], height=SIZE[1], exposure=1.5),
                              renderer.render(scene, width=SIZE[0], height=SIZE[1]))
    with pytest.raises(ValueError, match="tone_mapping must be one of none, aces_narkowicz"):
        renderer.render(scene, tone_mapping="filmic")
    with pytest.raises(ValueError, match="exposure must be a number from 0 to 1000"):
        renderer.render(scene, exposure=-1)
    with pytest.raises(ValueError, match="probe explains pictures without tone mapping"):
        scene.probe(10, 10, tone_mapping="aces_hill")


GLTF_MODELS = REPO / "tests" / "gltf"


@pytest.mark.parametrize("model", ["hierarchy.gltf", "materials.gltf", "textures.gltf"])
def test_a_gltf_model_is_the_command_lines_picture(renderer, cli, tmp_path, model):
    expected = cli_picture(cli, tmp_path, GLTF_MODELS / model, model)
    got = renderer.render(vkx3d.load(GLTF_MODELS / model), width=SIZE[0], height=SIZE[1])
    assert got[..., :3].any(), f"{model}: nothing drawn"
    assert np.array_equal(got, expected), f"{model}: differs from the command line"


def test_view_all_frames_the_scene_as_the_command_line_does(renderer, cli, tmp_path):
    # A small red box off to the side of a far Viewpoint: a few pixels, until view_all frames it.
    scene = tmp_path / "far.x3d"
    scene.write_text("<X3D><Scene><Viewpoint position='0 0 50'/><Transform translation='3 0 0'><Shape>"
                     "<Appearance><Material diffuseColor='1 0 0'/></Appearance><Box size='0.5 0.5 0.5'/>"
                     "</Shape></Transform></Scene></X3D>")
    plain = renderer.render(vkx3d.load(scene), width=SIZE[0], height=SIZE[1])
    framed = renderer.render(vkx3d.load(scene, view_all=True), width=SIZE[0], height=SIZE[1])
    assert np.array_equal(framed, cli_picture(cli, tmp_path, scene, "far", "--view-all"))
    red = lambda picture: int((picture[..., 0] > 60).sum())
    assert red(framed) > 20 * max(1, red(plain)), (red(plain), red(framed))
    with pytest.raises(ValueError, match="view_all must be True or False, not 1"):
        vkx3d.load(scene, view_all=1)
