#include "app/options.h"

#include "image/png.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <regex>
#include <vector>

namespace {

bool parseSize(const std::string& text, uint32_t& out) {
  uint32_t value = 0;
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || p != text.data() + text.size() || value < 1 || value > 16384) return false;
  out = value;
  return true;
}

bool parseNumber(const std::string& text, double& out) {
  double value = 0;
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(value)) return false;
  out = value;
  return true;
}

bool parseLimit(const std::string& text, uint64_t& out) {
  uint64_t value = 0;
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || p != text.data() + text.size() || value < 1) return false;
  out = value;
  return true;
}

}  // namespace

// An output that names one file per frame: a printf-style %d, %4d or %04d.
bool isFramePattern(const std::string& output) {
  static const std::regex pattern("%0?[0-9]*d");
  return std::regex_search(output, pattern);
}

bool isVideoOutput(const std::string& output) {
  auto endsWith = [&](std::string_view suffix) {
    return output.size() >= suffix.size() &&
           output.compare(output.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return endsWith(".mp4") || endsWith(".webm");
}

namespace {

// One entry per option: its names, the word for its value (none: a flag), its help text, and
// whether a batch LIST line may set it (what changes one picture, not the process). The
// table drives parsing, --help and the batch lines' check.
struct OptionSpec {
  std::vector<std::string_view> names;
  std::string_view value;  // "N", "WxH"... ; empty: a flag
  std::string_view help;   // lines after the first are continuation lines
  bool perScene = false;
  // Applies `value` (the flag's own name for a flag) to `o`: an error message, or "".
  std::string (*apply)(Options& o, const std::string& option, const std::string& value);
};

// The appliers that several options share: a size in pixels, a limit, one field each.
template <uint32_t Options::*Field>
std::string applySize(Options& o, const std::string& option, const std::string& v) {
  return parseSize(v, o.*Field) ? "" : option + " must be a whole number from 1 to 16384, got '" + v + "'";
}
template <uint64_t Options::*Field>
std::string applyLimit(Options& o, const std::string& option, const std::string& v) {
  return parseLimit(v, o.*Field) ? "" : option + " must be a whole number above 0, got '" + v + "'";
}

std::string needsOneOf(const std::string& option, const char* choices, const std::string& value) {
  return option + " must be " + choices + ", got '" + value + "'";
}

const std::vector<OptionSpec>& optionTable() {
  using O = Options;
  using S = const std::string&;
  static const std::vector<OptionSpec> table = {
      {{"--offscreen"}, "", "render to OUT.png; never touches X11 or GLFW", false,
       [](O& o, S, S) { return o.offscreen = true, std::string(); }},
      {{"-w", "--width"}, "N", "image width in pixels (default 800)", true, applySize<&Options::width>},
      {{"-h", "--height"}, "N", "image height in pixels (default 600)", true, applySize<&Options::height>},
      {{"--size"}, "WxH", "width and height at once", true,
       [](O& o, S, S v) {
         // WxH, as x3d-image's --size and view3dscene's --geometry.
         size_t x = v.find_first_of("xX");
         if (x == std::string::npos || !parseSize(v.substr(0, x), o.width) || !parseSize(v.substr(x + 1), o.height))
           return "--size must be WxH with each from 1 to 16384, got '" + v + "'";
         return std::string();
       }},
      {{"--shading"}, "MODE",
       "flat | gouraud | phong (default phong); offscreen also all:\n"
       "the three side by side, labelled, in one image 3W wide",
       true,
       [](O& o, S option, S v) {
         if (v == "flat") o.shading = vkx3d::Shading::Flat;
         else if (v == "gouraud") o.shading = vkx3d::Shading::Gouraud;
         else if (v == "phong") o.shading = vkx3d::Shading::Phong;
         else if (v == "all") o.shadingAll = true;
         else return needsOneOf(option, "flat, gouraud, phong or all", v);
         return std::string();
       }},
      {{"--msaa"}, "N",
       "1 | 2 | 4 | 8 samples per pixel (default 4; lowered, with one\n"
       "warning, to what the device offers)",
       true,
       [](O& o, S option, S v) {
         if (v != "1" && v != "2" && v != "4" && v != "8") return needsOneOf(option, "1, 2, 4 or 8", v);
         return o.msaa = uint32_t(std::stoul(v)), std::string();
       }},
      {{"--probe"}, "X,Y",
       "offscreen: explain pixel (X,Y) (repeatable): the surface, its\n"
       "normals, material, each light's terms, the equation's colour\n"
       "and the rendered one, in the first frame (with --shading all,\n"
       "in the Phong panel); on stdout, or stderr when OUT is -",
       false,
       [](O& o, S, S v) {
         size_t comma = v.find(',');
         uint32_t px = 0, py = 0;
         auto whole = [](const std::string& t, uint32_t& out) {
           auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
           return ec == std::errc() && p == t.data() + t.size() && !t.empty();
         };
         if (comma == std::string::npos || !whole(v.substr(0, comma), px) || !whole(v.substr(comma + 1), py))
           return "--probe must be X,Y in pixels, got '" + v + "'";
         return o.probes.emplace_back(px, py), std::string();
       }},
      {{"--probe-json"}, "", "print the probes as JSON", false,
       [](O& o, S, S) { return o.probeJson = true, std::string(); }},
      {{"--view-all"}, "", "move the bound Viewpoint back along its direction until the\n"
       "whole scene fits the view (a glTF model without a camera is\n"
       "framed so by itself)", true,
       [](O& o, S, S) { return o.viewAll = true, std::string(); }},
      {{"--headlight"}, "on|off", "override the scene's NavigationInfo headlight", true,
       [](O& o, S option, S v) {
         if (v != "on" && v != "off") return needsOneOf(option, "on or off", v);
         return o.headlight = v == "on", std::string();
       }},
      {{"--tone-mapping"}, "OP",
       "none (default) | aces_narkowicz | aces_hill | aces_hill_exposure_boost\n"
       "| khr_pbr_neutral: lit colours tone mapped as X_ITE's ToneMapping\n"
       "option does (the background is not)",
       true,
       [](O& o, S option, S v) {
         using T = vkx3d::ToneMapping;
         static const std::pair<const char*, T> names[] = {
             {"none", T::None}, {"aces_narkowicz", T::AcesNarkowicz}, {"aces_hill", T::AcesHill},
             {"aces_hill_exposure_boost", T::AcesHillExposureBoost}, {"khr_pbr_neutral", T::KhrPbrNeutral}};
         std::string lower(v);
         for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
         for (const auto& [name, op] : names)
           if (lower == name) return o.toneMapping = op, std::string();
         return needsOneOf(option, "none, aces_narkowicz, aces_hill, aces_hill_exposure_boost or khr_pbr_neutral", v);
       }},
      {{"--background"}, "scene|transparent",
       "scene (default): the scene's Background; transparent: none, and\n"
       "PNGs with alpha (0 where no surface is, the coverage at edges,\n"
       "translucent surfaces' own), their colours not mixed with any background",
       true,
       [](O& o, S option, S v) {
         if (v != "scene" && v != "transparent") return needsOneOf(option, "scene or transparent", v);
         return o.transparentBackground = v == "transparent", std::string();
       }},
      {{"--oit"}, "",
       "draw transparent surfaces order-independently (weighted blended,\n"
       "as X_ITE's OrderIndependentTransparency option): shapes that\n"
       "intersect look the same from every side (default: sorted back to\n"
       "front by their centres and blended)",
       true, [](O& o, S, S) { return o.oit = true, std::string(); }},
      {{"--exposure"}, "E",
       "lit colours times E before the tone mapping (default 1), as X_ITE's\n"
       "Exposure option",
       true,
       [](O& o, S, S v) {
         double e = 0;
         if (!parseNumber(v, e) || !(e >= 0 && e <= 1000))
           return "--exposure must be a number from 0 to 1000, got '" + v + "'";
         return o.exposure = float(e), std::string();
       }},
      {{"--texture-filter"}, "trilinear|reference",
       "trilinear (default), or what X_ITE's WebGL does (for comparisons)", true,
       [](O& o, S option, S v) {
         if (v == "trilinear") o.textureFilter = vkx3d::TextureFilter::Trilinear;
         else if (v == "reference") o.textureFilter = vkx3d::TextureFilter::Reference;
         else return needsOneOf(option, "trilinear or reference", v);
         return std::string();
       }},
      {{"--root"}, "DIR",
       "read no file outside DIR that the scene names (Inline,\n"
       "ExternProtoDeclare, ImageTexture, FontStyle font files), after\n"
       "resolving .. and symlinks; each refused url is one warning",
       false,
       [](O& o, S, S v) {
         std::error_code ec;
         if (!std::filesystem::is_directory(v, ec)) return "--root must be an existing folder, got '" + v + "'";
         return o.root = v, std::string();
       }},
      {{"--device"}, "NAME",
       "use the Vulkan device whose name contains NAME\n"
       "(default: a real GPU if present, else lavapipe)",
       false, [](O& o, S, S v) { return o.device = v, std::string(); }},
      {{"--validation"}, "", "enable the Vulkan validation layer and report its messages", false,
       [](O& o, S, S) { return o.validation = true, std::string(); }},
      {{"--time"}, "T",
       "the scene at simulation time T seconds (default 0; the scene\n"
       "starts at 0); with --frames, the time of the first frame; the\n"
       "window plays the animation from T",
       true,
       [](O& o, S, S v) {
         return parseNumber(v, o.time) ? "" : "--time must be a number of seconds, got '" + v + "'";
       }},
      {{"--frames"}, "N",
       "offscreen: render N frames, 1/F s apart, to OUT: a pattern\n"
       "with %d or %04d (frame numbers from 0), or a .mp4/.webm video\n"
       "(needs ffmpeg on PATH); window: close after N frames",
       true,
       [](O& o, S, S v) { return parseSize(v, o.frames) ? "" : "--frames must be from 1 to 16384, got '" + v + "'"; }},
      {{"--screenshot"}, "OUT.png", "window: at exit, write the last picture shown to OUT.png", false,
       [](O& o, S, S v) { return o.screenshot = v, std::string(); }},
      {{"--script"}, "\"CMD; CMD\"",
       "window: scripted input, one command before each frame:\n"
       "rotate YAW PITCH (degrees), pan DX DY (pixels), zoom STEPS,\n"
       "key 1|2|3|h|m|space|r|s|home|pageup|pagedown|f1|q,\n"
       "resize W H, reload, wait SECONDS, cpu (print the CPU time used)",
       false,
       [](O& o, S, S v) {
         std::string why;
         auto script = gpu::parseScript(v, &why);
         if (!script) return why;
         return o.script = std::move(*script), std::string();
       }},
      {{"--step"}, "SECONDS",
       "the event runtime's step for scenes whose state builds up\n"
       "over events (BooleanToggle, TimeTrigger...): run from 0 to\n"
       "the time in steps of SECONDS (default 1/60; 0.0001 to 1)",
       true,
       [](O& o, S, S v) {
         if (!parseNumber(v, o.step) || !(o.step >= 0.0001 && o.step <= 1.0))
           return "--step must be from 0.0001 to 1 seconds, got '" + v + "'";
         return std::string();
       }},
      {{"--fps"}, "F", "frames per second of a sequence (default 30)", true,
       [](O& o, S, S v) {
         if (!parseNumber(v, o.fps) || !(o.fps > 0 && o.fps <= 10000))
           return "--fps must be a number above 0 (at most 10000), got '" + v + "'";
         return std::string();
       }},
      {{"--batch"}, "LIST",
       "offscreen: render every line of LIST (- = stdin), each\n"
       "\"SCENE OUT [options]\": blank lines and # comments skipped,\n"
       "\"...\" quotes a path with blanks, relative paths relative to\n"
       "LIST's folder (stdin: the working directory); a line may set\n"
       "the options marked *",
       false, [](O& o, S, S v) { return o.batchList = v, std::string(); }},
      {{"--skip-existing"}, "",
       "offscreen: leave out a scene whose output is already there\n"
       "(a picture, or a pattern's last frame; videos render again):\n"
       "rerun a batch that was stopped to render only the rest",
       false, [](O& o, S, S) { return o.skipExisting = true, std::string(); }},
      {{"--stats"}, "",
       "print the phase times to stderr, one line each:\n"
       "\"vkx3d: stats: PHASE MS ms SCENE|total\" (README)",
       false, [](O& o, S, S) { return o.stats = true, std::string(); }},
      {{"--quiet"}, "", "print errors only: no warnings, no progress", false,
       [](O& o, S, S) { return o.quiet = true, std::string(); }},
      {{"--verbose"}, "", "also print the validation layer's performance and loader notes", false,
       [](O& o, S, S) { return o.verbose = true, std::string(); }},
      {{"--max-triangles"}, "N",
       "stop with an error past N triangles, lines and points counting\n"
       "every USE (default 50000000), in every frame and reload",
       true, applyLimit<&Options::maxTriangles>},
      {{"--max-instances"}, "N",
       "stop with an error past N node instances (default 2000000):\n"
       "runaway USE fan-out fails fast instead of eating memory",
       true, applyLimit<&Options::maxInstances>},
      {{"--help"}, "", "show this help", false, [](O& o, S, S) { return o.help = true, std::string(); }},
      {{"--version"}, "", "show the version", false, [](O& o, S, S) { return o.version = true, std::string(); }},
  };
  return table;
}

const OptionSpec* findOption(const std::string& name) {
  for (const OptionSpec& spec : optionTable())
    for (std::string_view n : spec.names)
      if (n == name) return &spec;
  return nullptr;
}

// The value a missing one asks for: "--size needs WxH", "--device needs a name"...
std::string needsValue(const std::string& option, std::string_view value) {
  if (value == "WxH" || value == "X,Y") return option + " needs " + std::string(value);
  if (value == "NAME") return option + " needs a name";
  if (value == "DIR") return option + " needs a folder";
  if (value == "OUT.png") return option + " needs a PNG path";
  if (value == "LIST") return option + " needs a LIST file (or - for stdin)";
  if (option == "--script") return option + " needs commands";
  return option + " needs a value";
}

}  // namespace

std::string helpText() {
  std::string options;
  for (const OptionSpec& spec : optionTable()) {
    std::string left;
    for (std::string_view n : spec.names) left += (left.empty() ? "" : ", ") + std::string(n);
    if (!spec.value.empty()) left += " " + std::string(spec.value);
    left = (spec.perScene ? "* " : "  ") + left;
    std::string_view help = spec.help;
    const size_t firstEnd = help.find('\n');
    std::string line = "  " + left;
    // The help text in a column from 27 on; a long name starts it on the next line.
    if (line.size() >= 27) options += line + "\n" + std::string(27, ' ');
    else options += line + std::string(27 - line.size(), ' ');
    options += std::string(help.substr(0, firstEnd)) + "\n";
    for (size_t at = firstEnd; at != std::string_view::npos;) {
      const size_t next = help.find('\n', at + 1);
      options += std::string(27, ' ') + std::string(help.substr(at + 1, next - at - 1)) + "\n";
      at = next;
    }
  }
  return R"(usage: vkx3d [options] SCENE.x3d                  open a preview window
       vkx3d --offscreen [options] SCENE.x3d OUT.png  render to a PNG (no display needed)
                                                  (.jpg/.jpeg: a JPEG; -: a PNG on stdout)
       vkx3d --offscreen --frames N [--fps F] [--time T] SCENE.x3d out_%04d.png|OUT.mp4|OUT.webm
                                                  render N frames of the animation
       vkx3d --offscreen [options] A.x3d A.png B.x3d B.png ...
       vkx3d --offscreen [options] --batch LIST|-  many scenes in one process (a batch)
       vkx3d diff A.png B.png [--out DIFF.png] [--threshold T] [--max-mae M]
                  [--max-share S] [--max-bias B]  compare two images (vkx3d diff --help)

options (* a batch LIST line may set it, too; --name=value works as well as --name value):
)" + options + R"(
window keys: drag to rotate, wheel to zoom, right/middle drag to pan, Home, PageUp/Down
  (Viewpoints), 1/2/3 flat/Gouraud/Phong, H headlight, M MSAA, Space pause, R reload (also
  when the file changes), S screenshot, F1 or ? the key list, Esc or Q quit

exit codes:
  0  success (warnings allowed)
  1  usage error (also: a .mp4/.webm output without ffmpeg installed)
  2  scene error (missing file, malformed XML, not an X3D document, a limit exceeded,
     out of memory while reading)
  3  Vulkan or device error (no Vulkan device, out of memory while rendering)
  4  the output file could not be written
  5  internal error (a bug: please report it with the scene)
  a batch: 0 when every scene rendered, else the code of its first failed scene (a bad
  LIST line is 1); a bad scene is reported and skipped, the rest still render
)";
}

namespace {

// Applies `args` (options and positionals, in order) to `o`; an error message, or "".
std::string applyArguments(Options& o, const std::vector<std::string>& args,
                           std::vector<std::string>& positional, bool perScene) {
  const int argc = int(args.size());
  for (int i = 0; i < argc; ++i) {
    std::string arg = args[i];
    std::string value;
    // --name=value and --name value both work.
    const bool inline_ = arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos;
    if (inline_) {
      value = arg.substr(arg.find('=') + 1);
      arg = arg.substr(0, arg.find('='));
    }
    const bool isOption = arg.size() > 1 && arg[0] == '-';  // "-" alone is stdout, a positional
    if (!isOption) {
      positional.push_back(arg);
      continue;
    }
    const OptionSpec* spec = findOption(arg);
    if (!spec) return "unknown option '" + arg + "'";
    if (perScene && !spec->perScene)
      return "option '" + arg + "' applies to the whole batch, not to one scene: give it on the command line";
    if (!spec->value.empty()) {
      if (value.empty()) {
        if (i + 1 >= argc) return needsValue(arg, spec->value);
        value = args[++i];
      }
      // A name, a folder or a path cannot be empty; an empty number says what it got.
      const bool named = spec->value == "NAME" || spec->value == "DIR" || spec->value == "OUT.png" ||
                         spec->value == "LIST";
      if (named && value.empty()) return needsValue(arg, spec->value);
    }
    if (std::string error = spec->apply(o, arg, value); !error.empty()) return error;
  }
  return "";
}

// The checks that need every option of one picture: an error message, or "".
std::string checkScene(const Options& o) {
  auto fail = [](std::string message) { return message; };
  for (auto [px, py] : o.probes)
    if (px >= o.width || py >= o.height)
      return fail("--probe " + std::to_string(px) + "," + std::to_string(py) + " is outside the " +
                  std::to_string(o.width) + "x" + std::to_string(o.height) + " image");
  if ((!o.probes.empty() || o.probeJson || o.shadingAll) && !o.offscreen)
    return fail(std::string(o.shadingAll ? "--shading all" : "--probe") + " needs --offscreen");
  if (o.transparentBackground && (!o.offscreen || o.shadingAll || isVideoOutput(o.output) ||
                                  image::formatForPath(o.output) == image::FileFormat::Jpeg))
    return fail("--background transparent writes PNGs: it needs --offscreen and a .png output (not JPEG, video or "
                "--shading all)");
  // The probe's equation is the picture's before tone mapping; it does not explain one after.
  if (!o.probes.empty() && (o.toneMapping != vkx3d::ToneMapping::None || o.exposure != 1.0f))
    return fail("--probe explains pictures without tone mapping: leave out --tone-mapping and --exposure");
  if (o.probeJson && o.probes.empty()) return fail("--probe-json needs at least one --probe X,Y");
  if (o.offscreen && !isVideoOutput(o.output) && image::formatForPath(o.output) == image::FileFormat::Unknown)
    return fail("the output's extension picks its format: .png, .jpg or .jpeg (or - for a PNG on "
                "stdout, or .mp4/.webm with --frames), got '" + o.output + "'");
  if (o.offscreen && o.frames > 1 && !isFramePattern(o.output) && !isVideoOutput(o.output) &&
      o.output != "-")
    return fail("--frames " + std::to_string(o.frames) + " needs an output pattern with %d (such as "
                "out_%04d.png) or a .mp4/.webm file, got '" + o.output + "'");
  return "";
}

// A batch writes many files at once from several threads: one stream cannot carry them.
std::string checkBatchScene(const Options& o) {
  if (o.output == "-") return "a batch writes files: '-' (stdout) is for a single scene";
  if (!o.probes.empty()) return "--probe explains one scene: it does not apply in a batch";
  return checkScene(o);
}

}  // namespace

ParsedOptions parseOptions(int argc, const char* const* argv) {
  ParsedOptions result;
  Options& o = result.options;
  std::vector<std::string> positional;
  auto fail = [&](std::string message) {
    result.error = std::move(message);
    return result;
  };
  std::string error = applyArguments(o, std::vector<std::string>(argv + 1, argv + argc), positional,
                                     /*perScene=*/false);
  if (!error.empty()) return fail(error);
  if (o.help || o.version) return result;
  if (o.skipExisting && !o.offscreen) return fail("--skip-existing needs --offscreen");
  if (!o.batchList.empty()) {
    if (!o.offscreen) return fail("--batch needs --offscreen");
    if (!positional.empty())
      return fail("--batch LIST takes its scenes from LIST, not from the command line (got '" +
                  positional[0] + "')");
    return result;  // each LIST line is checked when it is read (parseBatchLine)
  }
  if (o.offscreen && positional.size() > 2) {
    if (positional.size() % 2 != 0)
      return fail("--offscreen with several scenes needs pairs of SCENE.x3d OUT.png, got " +
                  std::to_string(positional.size()) + " paths");
    Options one = o;  // before o.jobs grows: a copy per pair would be quadratic
    for (size_t i = 0; i < positional.size(); i += 2) {
      one.output = positional[i + 1];
      if (std::string why = checkBatchScene(one); !why.empty())
        return fail("'" + positional[i] + " " + positional[i + 1] + "': " + why);
      o.jobs.emplace_back(positional[i], positional[i + 1]);
    }
    o.scene = o.jobs[0].first;
    o.output = o.jobs[0].second;
    return result;
  }
  size_t wanted = o.offscreen ? 2 : 1;
  if (positional.size() != wanted)
    return fail(o.offscreen ? "--offscreen needs SCENE.x3d and OUT.png"
                            : "expected one SCENE.x3d (or --offscreen SCENE.x3d OUT.png)");
  o.scene = positional[0];
  if (o.offscreen) o.output = positional[1];
  if (error = checkScene(o); !error.empty()) return fail(error);
  return result;
}

ParsedOptions parseBatchLine(const Options& base, const std::vector<std::string>& words) {
  ParsedOptions result;
  result.options = base;
  Options& o = result.options;
  o.batchList.clear();
  o.jobs.clear();
  std::vector<std::string> positional;
  result.error = applyArguments(o, words, positional, /*perScene=*/true);
  if (!result.error.empty()) return result;
  if (positional.size() != 2) {
    result.error = "expected SCENE OUT [options], got " + std::to_string(positional.size()) +
                   " path(s)";
    return result;
  }
  o.scene = positional[0];
  o.output = positional[1];
  result.error = checkBatchScene(o);
  return result;
}

scene::WorldSettings worldSettings(const Options& o) {
  return {.headlight = o.headlight,
          .maxTriangles = o.maxTriangles,
          .maxInstances = o.maxInstances,
          .time = o.time,
          .step = o.step,
          .viewport = {o.width, o.height},
          .flattensAgain = !o.offscreen || o.frames > 1,
          .urls = o.root.empty() ? base::UrlResolver() : base::UrlResolver(o.root),
          .viewAll = o.viewAll};
}
