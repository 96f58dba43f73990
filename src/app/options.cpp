#include "app/options.h"

#include "image/png.h"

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

bool parseSeconds(const std::string& text, double& out) {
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

std::string helpText() {
  return R"(usage: vkx3d [options] SCENE.x3d                  open a preview window
       vkx3d --offscreen [options] SCENE.x3d OUT.png  render to a PNG (no display needed)
                                                  (.jpg/.jpeg: a JPEG; -: a PNG on stdout)
       vkx3d --offscreen --frames N [--fps F] [--time T] SCENE.x3d out_%04d.png|OUT.mp4|OUT.webm
                                                  render N frames of the animation
       vkx3d --offscreen [options] A.x3d A.png B.x3d B.png ...
       vkx3d --offscreen [options] --batch LIST|-  many scenes in one process (a batch)
       vkx3d diff A.png B.png [--out DIFF.png] [--threshold T] [--max-mae M]
                  [--max-share S] [--max-bias B]  compare two images (vkx3d diff --help)

options:
  --offscreen              render to OUT.png; never touches X11 or GLFW
  -w, --width N            image width in pixels (default 800)
  -h, --height N           image height in pixels (default 600)
  --size WxH               width and height at once
  --shading MODE           flat | gouraud | phong (default phong); offscreen also all:
                           the three side by side, labelled, in one image 3W wide
  --msaa N                 1 | 2 | 4 | 8 samples per pixel (default 4; lowered, with one
                           warning, to what the device offers)
  --probe X,Y              offscreen: explain pixel (X,Y) (repeatable): the surface, its
                           normals, material, each light's terms, the equation's colour
                           and the rendered one, in the first frame (with --shading all,
                           in the Phong panel); on stdout, or stderr when OUT is -
  --probe-json             print the probes as JSON
  --headlight on|off       override the scene's NavigationInfo headlight
  --texture-filter trilinear|reference
                           trilinear (default), or what X_ITE's WebGL does (for comparisons)
  --root DIR               read no file outside DIR that the scene names (Inline,
                           ExternProtoDeclare, ImageTexture, FontStyle font files), after
                           resolving .. and symlinks; each refused url is one warning
  --device NAME            use the Vulkan device whose name contains NAME
                           (default: a real GPU if present, else lavapipe)
  --validation             enable the Vulkan validation layer and report its messages
  --time T                 the scene at simulation time T seconds (default 0; the scene
                           starts at 0); with --frames, the time of the first frame; the
                           window plays the animation from T
  --frames N               offscreen: render N frames, 1/F s apart, to OUT: a pattern
                           with %d or %04d (frame numbers from 0), or a .mp4/.webm video
                           (needs ffmpeg on PATH); window: close after N frames
  --screenshot OUT.png     window: at exit, write the last picture shown to OUT.png
  --script "CMD; CMD"      window: scripted input, one command before each frame:
                           rotate YAW PITCH (degrees), pan DX DY (pixels), zoom STEPS,
                           key 1|2|3|h|m|space|r|s|home|pageup|pagedown|f1|q,
                           resize W H, reload, wait SECONDS, cpu (print the CPU time used)
  --fps F                  frames per second of a sequence (default 30)
  --batch LIST             offscreen: render every line of LIST (- = stdin), each
                           "SCENE OUT [options]": blank lines and # comments skipped,
                           "..." quotes a path with blanks, relative paths relative to
                           LIST's folder (stdin: the working directory); a line may set
                           -w -h --size --shading --msaa --headlight --texture-filter
                           --time --frames --fps --max-triangles --max-instances
  --stats                  print the phase times to stderr, one line each:
                           "vkx3d: stats: PHASE MS ms SCENE|total" (README)
  --quiet                  print errors only: no warnings, no progress
  --verbose                also print the validation layer's performance and loader notes
  --max-triangles N        stop with an error past N triangles, lines and points counting
                           every USE (default 50000000)
  --max-instances N        stop with an error past N node instances (default 2000000):
                           runaway USE fan-out fails fast instead of eating memory
  --help                   show this help
  --version                show the version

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

// What a batch LIST line may set: what changes one picture, not the process.
bool settablePerScene(const std::string& option) {
  static const char* const kPerScene[] = {
      "-w", "--width", "-h", "--height", "--size", "--shading", "--msaa", "--headlight",
      "--texture-filter", "--time", "--frames", "--fps", "--max-triangles", "--max-instances"};
  for (const char* name : kPerScene)
    if (option == name) return true;
  return false;
}

// Applies `args` (options and positionals, in order) to `o`; an error message, or "".
std::string applyArguments(Options& o, const std::vector<std::string>& args,
                           std::vector<std::string>& positional, bool perScene) {
  auto fail = [](std::string message) { return message; };
  const int argc = int(args.size());
  for (int i = 0; i < argc; ++i) {
    std::string arg = args[i];
    std::string value;
    // --name=value and --name value both work.
    if (arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos) {
      value = arg.substr(arg.find('=') + 1);
      arg = arg.substr(0, arg.find('='));
    }
    auto takeValue = [&]() -> bool {
      if (!value.empty()) return true;
      if (i + 1 >= argc) return false;
      value = args[++i];
      return true;
    };
    const bool isOption = arg.size() > 1 && arg[0] == '-';  // "-" alone is stdout, a positional
    if (perScene && isOption && !settablePerScene(arg)) {
      static const std::regex known("--(help|version|offscreen|quiet|validation|verbose|probe|"
                                    "probe-json|script|screenshot|device|stats|batch|root)");
      if (std::regex_match(arg, known))
        return fail("option '" + arg + "' applies to the whole batch, not to one scene: give it "
                    "on the command line");
      return fail("unknown option '" + arg + "'");
    }
    if (arg == "--help") {
      o.help = true;
    } else if (arg == "--version") {
      o.version = true;
    } else if (arg == "--offscreen") {
      o.offscreen = true;
    } else if (arg == "--quiet") {
      o.quiet = true;
    } else if (arg == "--validation") {
      o.validation = true;
    } else if (arg == "--verbose") {
      o.verbose = true;
    } else if (arg == "--max-triangles" || arg == "--max-instances") {
      if (!takeValue()) return fail(arg + " needs a value");
      if (!parseLimit(value, arg == "--max-triangles" ? o.maxTriangles : o.maxInstances))
        return fail(arg + " must be a whole number above 0, got '" + value + "'");
    } else if (arg == "-w" || arg == "--width" || arg == "-h" || arg == "--height") {
      bool width = arg == "-w" || arg == "--width";
      if (!takeValue()) return fail(arg + " needs a value");
      if (!parseSize(value, width ? o.width : o.height))
        return fail(arg + " must be a whole number from 1 to 16384, got '" + value + "'");
    } else if (arg == "--size") {
      // WxH, as x3d-image's --size and view3dscene's --geometry.
      if (!takeValue()) return fail("--size needs WxH");
      size_t x = value.find_first_of("xX");
      if (x == std::string::npos || !parseSize(value.substr(0, x), o.width) ||
          !parseSize(value.substr(x + 1), o.height))
        return fail("--size must be WxH with each from 1 to 16384, got '" + value + "'");
    } else if (arg == "--probe") {
      if (!takeValue()) return fail("--probe needs X,Y");
      size_t comma = value.find(',');
      uint32_t px = 0, py = 0;
      auto whole = [](const std::string& t, uint32_t& out) {
        auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
        return ec == std::errc() && p == t.data() + t.size() && !t.empty();
      };
      if (comma == std::string::npos || !whole(value.substr(0, comma), px) ||
          !whole(value.substr(comma + 1), py))
        return fail("--probe must be X,Y in pixels, got '" + value + "'");
      o.probes.emplace_back(px, py);
    } else if (arg == "--probe-json") {
      o.probeJson = true;
    } else if (arg == "--frames") {
      if (!takeValue()) return fail("--frames needs a value");
      if (!parseSize(value, o.frames)) return fail("--frames must be from 1 to 16384, got '" + value + "'");
    } else if (arg == "--time") {
      if (!takeValue()) return fail("--time needs a value");
      if (!parseSeconds(value, o.time)) return fail("--time must be a number of seconds, got '" + value + "'");
    } else if (arg == "--fps") {
      if (!takeValue()) return fail("--fps needs a value");
      if (!parseSeconds(value, o.fps) || !(o.fps > 0 && o.fps <= 10000))
        return fail("--fps must be a number above 0 (at most 10000), got '" + value + "'");
    } else if (arg == "--shading") {
      if (!takeValue()) return fail("--shading needs a value");
      if (value == "flat") o.shading = vkx3d::Shading::Flat;
      else if (value == "gouraud") o.shading = vkx3d::Shading::Gouraud;
      else if (value == "phong") o.shading = vkx3d::Shading::Phong;
      else if (value == "all") o.shadingAll = true;
      else return fail("--shading must be flat, gouraud, phong or all, got '" + value + "'");
    } else if (arg == "--msaa") {
      if (!takeValue()) return fail("--msaa needs a value");
      if (value != "1" && value != "2" && value != "4" && value != "8")
        return fail("--msaa must be 1, 2, 4 or 8, got '" + value + "'");
      o.msaa = uint32_t(std::stoul(value));
    } else if (arg == "--headlight") {
      if (!takeValue()) return fail("--headlight needs a value");
      if (value != "on" && value != "off")
        return fail("--headlight must be on or off, got '" + value + "'");
      o.headlight = value == "on";
    } else if (arg == "--texture-filter") {
      if (!takeValue()) return fail("--texture-filter needs a value");
      if (value == "trilinear") o.textureFilter = vkx3d::TextureFilter::Trilinear;
      else if (value == "reference") o.textureFilter = vkx3d::TextureFilter::Reference;
      else return fail("--texture-filter must be trilinear or reference, got '" + value + "'");
    } else if (arg == "--script") {
      if (!takeValue()) return fail("--script needs commands");
      std::string why;
      auto script = gpu::parseScript(value, &why);
      if (!script) return fail(why);
      o.script = std::move(*script);
    } else if (arg == "--screenshot") {
      if (!takeValue() || value.empty()) return fail("--screenshot needs a PNG path");
      o.screenshot = value;
    } else if (arg == "--stats") {
      o.stats = true;
    } else if (arg == "--batch") {
      if (!takeValue() || value.empty()) return fail("--batch needs a LIST file (or - for stdin)");
      o.batchList = value;
    } else if (arg == "--root") {
      if (!takeValue() || value.empty()) return fail("--root needs a folder");
      std::error_code ec;
      if (!std::filesystem::is_directory(value, ec))
        return fail("--root must be an existing folder, got '" + value + "'");
      o.root = value;
    } else if (arg == "--device") {
      if (!takeValue() || value.empty()) return fail("--device needs a name");
      o.device = value;
    } else if (isOption) {
      return fail("unknown option '" + arg + "'");
    } else {
      positional.push_back(arg);
    }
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
          .flattensAgain = !o.offscreen || o.frames > 1,
          .urls = o.root.empty() ? base::UrlResolver() : base::UrlResolver(o.root)};
}
