"""X3D scenes rendered headless with Vulkan, to numpy arrays.

>>> import vkx3d
>>> image = vkx3d.render("scene.x3d", width=400, height=300)      # (300, 400, 3) uint8
>>> scene = vkx3d.load("scene.x3d")
>>> scene.set("Paint", "diffuseColor", (0, 0.5, 1))
>>> color, depth = scene.render(depth=True)                        # depth: float32, inf = sky

The pixels are the ones ``vkx3d --offscreen`` writes for the same options. The work is done by
libvkx3d (the C++ library the command line is made of) through the extension ``_vkx3d``; this
module checks the arguments and turns the library's diagnostics into exceptions and warnings.
"""

from __future__ import annotations

import json
import os
import tempfile
import threading
import warnings
from dataclasses import dataclass
from typing import Any, Iterable, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _vkx3d
from ._vkx3d import DeviceError

__version__: str = _vkx3d.version()

DeviceError.__doc__ = ("No usable Vulkan device, or Vulkan failed (never a bad scene); the message "
                       "says what to install when there is no driver at all.")

__all__ = [
    "render", "load", "loads", "diff", "read_png", "write_png", "Scene", "Renderer", "Diagnostic",
    "SceneError", "SceneWarning", "DeviceError", "SHADINGS", "TEXTURE_FILTERS", "TONE_MAPPINGS",
]

PathLike = Union[str, "os.PathLike[str]"]

SHADINGS: Tuple[str, ...] = ("flat", "gouraud", "phong")  # the library's Shading, in order
TEXTURE_FILTERS: Tuple[str, ...] = ("trilinear", "reference")  # its TextureFilter, in order
# Its ToneMapping, in order (X_ITE's ToneMapping option, lower case, as --tone-mapping).
TONE_MAPPINGS: Tuple[str, ...] = ("none", "aces_narkowicz", "aces_hill", "aces_hill_exposure_boost",
                                  "khr_pbr_neutral")
_MSAA = (1, 2, 4, 8)
_DEFAULT_LIMITS = {"max_triangles": 50_000_000, "max_instances": 2_000_000}


@dataclass(frozen=True)
class Diagnostic:
    """A message about the scene: ``severity`` is "error" or "warning"; ``line`` 0 means the
    file as a whole; ``column`` (1-based) is given by the ClassicVRML and JSON readers' syntax
    errors, else 0."""

    severity: str
    file: str
    line: int
    column: int
    message: str

    def __str__(self) -> str:
        place = f"{self.file}:{self.line}" if self.line > 0 else self.file
        if self.line > 0 and self.column > 0:
            place += f":{self.column}"
        return f"{place}: {self.severity}: {self.message}"


class SceneError(ValueError):
    """The scene could not be loaded, or a field could not be set: ``file`` and ``line`` of
    the first error, and every ``diagnostics`` entry."""

    def __init__(self, message: str, file: str = "", line: int = 0,
                 diagnostics: Sequence[Diagnostic] = ()) -> None:
        super().__init__(message)
        self.file = file
        self.line = line
        self.diagnostics: List[Diagnostic] = list(diagnostics)


class SceneWarning(UserWarning):
    """A warning about the scene (an unsupported node, a bad value that was replaced...)."""


def _diagnostic(raw: Tuple[str, str, int, int, str]) -> Diagnostic:
    return Diagnostic(*raw)


def _is_diagnostic(got: Tuple[Any, ...]) -> bool:
    """get_field's answer is a field (type name, components: int, ...) or a diagnostic
    (severity, file: str, ...)."""
    return isinstance(got[1], str)


def _error_from(raw: Tuple[str, str, int, int, str]) -> SceneError:
    d = _diagnostic(raw)
    return SceneError(str(d), d.file, d.line, [d])


# --- Keywords ------------------------------------------------------------------------------

def _positive_int(name: str, value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise ValueError(f"{name} must be a positive integer, not {value!r}")
    return int(value)


def _choice(name: str, value: Any, choices: Sequence[str]) -> int:
    if not isinstance(value, str) or value.lower() not in choices:
        raise ValueError(f"{name} must be one of {', '.join(choices)}; not {value!r}")
    return choices.index(value.lower())


def _optional_bool(name: str, value: Any) -> Optional[bool]:
    if value is None or isinstance(value, (bool, np.bool_)):
        return None if value is None else bool(value)
    raise ValueError(f"{name} must be True, False or None, not {value!r}")


def _time(value: Any) -> float:
    try:
        t = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"time must be a number of seconds, not {value!r}") from None
    if not np.isfinite(t):
        raise ValueError(f"time must be finite, not {value!r}")
    return t


@dataclass(frozen=True)
class _RenderKeywords:
    width: int
    height: int
    shading: int
    msaa: int
    texture_filter: int
    headlight: Optional[bool]
    alpha: bool
    depth: bool
    tone_mapping: int
    exposure: float
    oit: bool

    @staticmethod
    def check(width: Any = 800, height: Any = 600, shading: Any = "phong", msaa: Any = 4,
              headlight: Any = None, texture_filter: Any = "trilinear", alpha: Any = False,
              depth: Any = False, tone_mapping: Any = "none", exposure: Any = 1.0,
              oit: Any = False) -> "_RenderKeywords":
        if msaa not in _MSAA or isinstance(msaa, bool):
            raise ValueError(f"msaa must be 1, 2, 4 or 8, not {msaa!r}")
        for name, flag in (("alpha", alpha), ("depth", depth), ("oit", oit)):
            if not isinstance(flag, (bool, np.bool_)):
                raise ValueError(f"{name} must be True or False, not {flag!r}")
        if (isinstance(exposure, bool) or not isinstance(exposure, (int, float, np.number))
                or not 0 <= float(exposure) <= 1000):
            raise ValueError(f"exposure must be a number from 0 to 1000, not {exposure!r}")
        return _RenderKeywords(_positive_int("width", width), _positive_int("height", height),
                               _choice("shading", shading, SHADINGS), int(msaa),
                               _choice("texture_filter", texture_filter, TEXTURE_FILTERS),
                               _optional_bool("headlight", headlight), bool(alpha), bool(depth),
                               _choice("tone_mapping", tone_mapping, TONE_MAPPINGS),
                               float(exposure), bool(oit))


# --- Scene ---------------------------------------------------------------------------------

def _warn(diagnostics: Iterable[Diagnostic]) -> None:
    for d in diagnostics:
        if d.severity == "warning":
            warnings.warn_explicit(d.message, SceneWarning, d.file or "<scene>", max(d.line, 1))


def _quoted(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _field_text(type_name: str, components: int, multiple: bool, value: Any) -> str:
    """A Python value as the field's text in the XML encoding (what an attribute would say)."""
    if type_name == "SFString":
        if not isinstance(value, str):
            raise ValueError(f"an SFString is set from a str, not {type(value).__name__}")
        return value
    if type_name == "MFString":
        strings = [value] if isinstance(value, str) else list(value)
        if not all(isinstance(s, str) for s in strings):
            raise ValueError("an MFString is set from a str or a sequence of str")
        return " ".join(_quoted(s) for s in strings)
    if type_name == "SFBool":
        if not isinstance(value, (bool, np.bool_)):
            raise ValueError(f"an SFBool is set from True or False, not {value!r}")
        return "true" if value else "false"
    try:
        numbers = np.asarray(value, dtype=np.float64).ravel()
    except (TypeError, ValueError):
        raise ValueError(f"a {type_name} is set from numbers, not {value!r}") from None
    if not np.all(np.isfinite(numbers)):
        raise ValueError(f"a {type_name} cannot hold inf or nan")
    if (not multiple and numbers.size != components) or numbers.size % components:
        per = f"{components} numbers" + (" per value" if multiple else "")
        raise ValueError(f"a {type_name} takes {per}; got {numbers.size}")
    if type_name.endswith("Int32"):
        if not np.all(numbers == np.round(numbers)):
            raise ValueError(f"a {type_name} takes integers")
        return " ".join(str(int(n)) for n in numbers)
    return " ".join(map(repr, numbers.tolist()))


def _field_value(type_name: str, components: int, multiple: bool, numbers: np.ndarray,
                 strings: List[str]) -> Any:
    if type_name == "SFString":
        return strings[0] if strings else ""
    if type_name == "MFString":
        return list(strings)
    if type_name == "SFBool":
        return bool(numbers[0])
    if type_name == "SFInt32":
        return int(numbers[0])
    if type_name == "MFInt32":
        return numbers.astype(np.int32)
    if multiple:
        return numbers.reshape(-1, components) if components > 1 else numbers
    if components == 1:
        return float(numbers[0])
    return tuple(float(n) for n in numbers)


class Scene:
    """A loaded X3D scene (``vkx3d.load``, ``vkx3d.loads``): render it, read and set its
    fields, move its animation in time. Setting a field or the time keeps the parsed scene:
    the next render shows the change without reading the file again."""

    def __init__(self, world: "_vkx3d.World", source: str) -> None:
        self._world = world
        self._source = source

    def __repr__(self) -> str:
        return f"<vkx3d.Scene {self._source!r} at t = {self.time:g} s>"

    @property
    def diagnostics(self) -> List[Diagnostic]:
        """What loading said: a list of ``Diagnostic`` (warnings; a loaded scene has no errors)."""
        return [_diagnostic(d) for d in self._world.diagnostics]

    @property
    def viewpoints(self) -> List[str]:
        """The scene's Viewpoints in file order: each one's DEF name, else its description."""
        return list(self._world.viewpoints)

    @property
    def animates(self) -> bool:
        """Whether a TimeSensor or a follower drives something, so that the time changes the picture."""
        return self._world.animates

    @property
    def time(self) -> float:
        """The simulation time the scene is at, in seconds (``at`` moves it)."""
        return self._world.time

    def at(self, time: float) -> "Scene":
        """Moves the animation to ``time`` seconds and returns this scene (for
        ``scene.at(2.5).render()``). A limit exceeded at that time raises ``SceneError``."""
        error = self._world.go_to(_time(time))
        if error is not None:
            raise _error_from(error)
        return self

    def get(self, def_name: str, field: str) -> Any:
        """The value of a field of the node DEF'd ``def_name``: a bool, int, float or str for
        single values, a tuple for vectors and colours (SFVec3f, SFRotation...), a numpy array
        for MF fields ((n, 3) for MFVec3f), a list for MFString."""
        got = self._world.get_field(str(def_name), str(field))
        if _is_diagnostic(got):
            raise _error_from(got)
        return _field_value(*got)

    def set(self, def_name: str, field: str, value: Any) -> None:
        """Sets a field as the file could have (numbers, bools, strings, tuples, sequences or
        numpy arrays for MF fields); the next render shows it. A bad value, an unknown node or
        field raises ``SceneError`` (``ValueError``) and changes nothing."""
        got = self._world.get_field(str(def_name), str(field))
        if _is_diagnostic(got):
            raise _error_from(got)
        type_name, components, multiple, _, _ = got
        text = _field_text(type_name, components, multiple, value)
        error = self._world.set_field(str(def_name), str(field), text)
        if error is not None:
            raise _error_from(error)

    def render(self, width: int = 800, height: int = 600, shading: str = "phong",
               time: Optional[float] = None, msaa: int = 4, headlight: Optional[bool] = None,
               texture_filter: str = "trilinear", alpha: bool = False, depth: bool = False,
               tone_mapping: str = "none", exposure: float = 1.0, oit: bool = False
               ) -> Union[np.ndarray, Tuple[np.ndarray, np.ndarray]]:
        """Renders with the shared default ``Renderer``; the keywords are ``vkx3d.render``'s."""
        return _default_renderer().render(self, width=width, height=height, shading=shading,
                                          time=time, msaa=msaa, headlight=headlight,
                                          texture_filter=texture_filter, alpha=alpha, depth=depth,
                                          tone_mapping=tone_mapping, exposure=exposure, oit=oit)

    def probe(self, x: int, y: int, width: int = 800, height: int = 600,
              shading: str = "phong", **keywords: Any) -> dict:
        """Why pixel (x, y) of the picture ``render`` makes with these keywords has its colour:
        the same keys as one element of ``vkx3d --probe-json``."""
        if keywords.pop("depth", False):
            raise ValueError("probe renders the picture only: depth is not one of its keywords")
        if keywords.get("tone_mapping", "none") != "none" or keywords.get("exposure", 1.0) != 1.0:
            raise ValueError("probe explains pictures without tone mapping: leave out tone_mapping and exposure")
        kw = _RenderKeywords.check(width=width, height=height, shading=shading, **keywords)
        if not (0 <= x < kw.width and 0 <= y < kw.height):
            raise ValueError(f"pixel ({x}, {y}) is outside the {kw.width}x{kw.height} picture")
        image = self.render(width=width, height=height, shading=shading, **keywords)
        text = _vkx3d.probe_json(self._world, image, int(x), int(y), kw.shading)
        return json.loads(text)[0]

    def _repr_png_(self) -> bytes:
        """The scene as a PNG, for notebooks (400x300)."""
        image = self.render(width=400, height=300)
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "scene.png")
            write_png(path, image)
            with open(path, "rb") as f:
                return f.read()


def _loaded(world: "_vkx3d.World", source: str) -> Scene:
    diagnostics = [_diagnostic(d) for d in world.diagnostics]
    if not world.ok:
        errors = [d for d in diagnostics if d.severity == "error"]
        first = errors[0] if errors else Diagnostic("error", source, 0, 0, "the scene did not load")
        raise SceneError(str(first), first.file, first.line, diagnostics)
    _warn(diagnostics)
    return Scene(world, source)


def _step(value: Any) -> float:
    try:
        s = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"step must be a number of seconds, not {value!r}") from None
    if not 0.0001 <= s <= 1.0:
        raise ValueError(f"step must be from 0.0001 to 1 seconds, not {value!r}")
    return s


def _load_keywords(time: Any, step: Any, headlight: Any, root: Any, max_triangles: Any,
                   max_instances: Any, view_all: Any) -> dict:
    if not isinstance(view_all, (bool, np.bool_)):
        raise ValueError(f"view_all must be True or False, not {view_all!r}")
    return {"time": _time(time), "step": _step(step), "headlight": _optional_bool("headlight", headlight),
            "max_triangles": _positive_int("max_triangles", max_triangles),
            "max_instances": _positive_int("max_instances", max_instances),
            "root": "" if root is None else os.fspath(root), "view_all": bool(view_all)}


def load(path: PathLike, *, time: float = 0.0, step: float = 1 / 60, headlight: Optional[bool] = None,
         root: Optional[PathLike] = None, max_triangles: int = 50_000_000,
         max_instances: int = 2_000_000, view_all: bool = False) -> Scene:
    """Reads an X3D file (XML, ClassicVRML, VRML 97 or JSON, plain or gzip-compressed) or a
    glTF 2.0 model (``.gltf``, ``.glb``; its bytes decide) into a ``Scene`` at simulation time
    ``time``. A scene whose state builds up
    over events (a BooleanToggle...) is run from 0 in steps of ``step`` seconds (from 0.0001 to
    1), as the command line's ``--step``. ``headlight`` overrides
    NavigationInfo's; ``root``: no file outside that folder is read for the scene's urls; past
    either limit the scene does not load. ``view_all``: the bound Viewpoint is moved back
    along its direction until the whole scene fits the view (the command line's
    ``--view-all``; a glTF model without a camera is framed so anyway). A missing file raises
    ``FileNotFoundError``, a scene with errors ``SceneError``; warnings go to ``warnings`` as
    ``SceneWarning``."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(2, "No such file", path)
    kw = _load_keywords(time, step, headlight, root, max_triangles, max_instances, view_all)
    return _loaded(_vkx3d.World.load_file(path, **kw), path)


def loads(text: str, base_dir: Optional[PathLike] = None, *, name: str = "<string>",
          time: float = 0.0, step: float = 1 / 60, headlight: Optional[bool] = None,
          root: Optional[PathLike] = None, max_triangles: int = 50_000_000,
          max_instances: int = 2_000_000, view_all: bool = False) -> Scene:
    """A ``Scene`` from X3D text in any encoding, or glTF JSON (its first characters decide),
    with ``load``'s keywords. Relative urls (Inline, textures) are relative to ``base_dir``
    (default: the working directory); messages call the text ``name``."""
    if not isinstance(text, str):
        raise ValueError(f"loads takes the scene's text as a str, not {type(text).__name__}")
    # A relative name is relative to the working directory, as the urls then are.
    file_name = name if base_dir is None else os.path.join(os.fspath(base_dir), name)
    kw = _load_keywords(time, step, headlight, root, max_triangles, max_instances, view_all)
    return _loaded(_vkx3d.World.load_string(text, file_name, **kw), file_name)


# --- Renderer ------------------------------------------------------------------------------

class Renderer:
    """A Vulkan device with its pipelines and render target, kept from render to render.

    ``device``: a substring of the device's name (None: a GPU if there is one, else lavapipe);
    ``validation``: run under VK_LAYER_KHRONOS_validation (``validation_messages`` counts what
    it said). No device raises ``DeviceError``. One Renderer renders one scene at a time (a
    second thread waits); threads with their own Renderers render at once.
    """

    def __init__(self, device: Optional[str] = None, validation: bool = False) -> None:
        self._lock = threading.Lock()
        self._renderer: Optional[_vkx3d.Renderer] = _vkx3d.Renderer(device or "", bool(validation))

    def __enter__(self) -> "Renderer":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def close(self) -> None:
        """Releases the device now (it is also released when the Renderer is collected)."""
        with self._lock:
            self._renderer = None

    def _live(self) -> "_vkx3d.Renderer":
        if self._renderer is None:
            raise ValueError("the Renderer is closed")
        return self._renderer

    @property
    def device_name(self) -> str:
        return self._live().device_name

    @property
    def validation_messages(self) -> int:
        return self._live().validation_messages

    @property
    def notes(self) -> List[str]:
        """What the device changed (an MSAA level it does not offer, lowered)."""
        return list(self._live().notes)

    def render(self, scene: Union[PathLike, Scene], width: int = 800, height: int = 600,
               shading: str = "phong", time: Optional[float] = None, msaa: int = 4,
               headlight: Optional[bool] = None, texture_filter: str = "trilinear",
               alpha: bool = False, depth: bool = False, tone_mapping: str = "none",
               exposure: float = 1.0, oit: bool = False
               ) -> Union[np.ndarray, Tuple[np.ndarray, np.ndarray]]:
        """``vkx3d.render`` on this Renderer's device."""
        kw = _RenderKeywords.check(width, height, shading, msaa, headlight, texture_filter,
                                   alpha, depth, tone_mapping, exposure, oit)
        if isinstance(scene, Scene):
            if time is not None and _time(time) != scene.time:
                scene.at(time)
        else:
            scene = load(scene, time=0.0 if time is None else time)
        with self._lock:
            return self._live().render(scene._world, kw.width, kw.height, kw.shading, kw.msaa,
                                       kw.texture_filter, kw.headlight, kw.alpha, kw.depth,
                                       kw.tone_mapping, kw.exposure, kw.oit)


_default: Optional[Renderer] = None
_default_lock = threading.Lock()


def _default_renderer() -> Renderer:
    global _default
    with _default_lock:
        if _default is None:
            _default = Renderer()
        return _default


def render(scene: Union[PathLike, Scene], width: int = 800, height: int = 600,
           shading: str = "phong", time: Optional[float] = None, msaa: int = 4,
           headlight: Optional[bool] = None, texture_filter: str = "trilinear",
           alpha: bool = False, depth: bool = False, tone_mapping: str = "none",
           exposure: float = 1.0, oit: bool = False
           ) -> Union[np.ndarray, Tuple[np.ndarray, np.ndarray]]:
    """Renders a scene (a path or a ``Scene``) to a ``(height, width, 3)`` uint8 array, rows top
    to bottom: the pixels ``vkx3d --offscreen`` writes with the same options.

    ``shading``: "flat", "gouraud" or "phong"; ``time``: seconds (None: 0 for a path, the
    Scene's own time for a Scene); ``msaa``: 1, 2, 4 or 8 (lowered to what the device offers,
    see ``Renderer.notes``); ``headlight``: overrides NavigationInfo's; ``texture_filter``:
    "trilinear" or "reference" (X_ITE's); ``alpha``: a 4th channel, 0 where no surface was
    drawn (R, G, B unchanged); ``depth``: also return a float32 ``(height, width)`` array of
    distances along the view direction in scene units, ``numpy.inf`` where nothing was drawn
    (the nearest opaque surface: transparent ones write no depth); ``tone_mapping``: one of
    ``TONE_MAPPINGS`` and ``exposure``: as ``--tone-mapping`` and ``--exposure`` (X_ITE's
    ToneMapping and Exposure options); ``oit``: transparency order-independently, as ``--oit``.
    Uses one shared Renderer.
    """
    return _default_renderer().render(scene, width=width, height=height, shading=shading,
                                      time=time, msaa=msaa, headlight=headlight,
                                      texture_filter=texture_filter, alpha=alpha, depth=depth,
                                      tone_mapping=tone_mapping, exposure=exposure, oit=oit)


# --- diff ----------------------------------------------------------------------------------

def _image(value: Union[PathLike, np.ndarray], which: str) -> np.ndarray:
    if isinstance(value, np.ndarray):
        if value.dtype != np.uint8 or value.ndim != 3 or value.shape[2] not in (3, 4):
            raise ValueError(f"{which} must be a (height, width, 3 or 4) uint8 array; "
                             f"got {value.dtype} {value.shape}")
        return np.ascontiguousarray(value)
    path = os.fspath(value)
    if not os.path.isfile(path):
        raise FileNotFoundError(2, "No such file", path)
    image = _vkx3d.read_png(path)
    if image is None:
        raise ValueError(f"{path}: not a PNG that vkx3d can read")
    return image


def read_png(path: PathLike) -> np.ndarray:
    """A PNG file as a (height, width, 3) uint8 array (alpha dropped), as ``vkx3d diff`` reads it."""
    return _image(path, "path")


def write_png(path: PathLike, image: np.ndarray) -> None:
    """Writes a (height, width, 3 or 4) uint8 array as an RGB PNG (alpha is not written)."""
    image = _image(image, "image")
    if not _vkx3d.write_png(os.fspath(path), image):
        raise OSError(f"{os.fspath(path)}: cannot be written")


def diff(a: Union[PathLike, np.ndarray], b: Union[PathLike, np.ndarray],
         threshold: int = 16) -> dict:
    """``vkx3d diff`` on two images (arrays or PNG paths) of one size, over R, G and B:
    ``mae`` (mean absolute error, levels of 255), ``max``, ``share`` (fraction of pixels with a
    channel off by more than ``threshold``), ``bias`` (mean signed a - b per channel over the
    surfaces' interiors) and ``psnr`` (dB; inf for equal images)."""
    if isinstance(threshold, bool) or not isinstance(threshold, (int, np.integer)) or not 0 <= threshold <= 255:
        raise ValueError(f"threshold must be an integer from 0 to 255, not {threshold!r}")
    mae, largest, share, bias, psnr = _vkx3d.compare(_image(a, "a"), _image(b, "b"), int(threshold))
    return {"mae": mae, "max": largest, "share": share, "bias": tuple(bias), "psnr": psnr}
