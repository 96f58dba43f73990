#include <array>
#include "test_support.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <sys/wait.h>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include <zlib.h>

#include "image/compare.h"
#include "image/png.h"
#include "scene/camera.h"
#include "scene/flatten.h"

namespace testing_support {

bool inCI() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

gpu::Device* testDevice(std::string* why) {
  static std::unique_ptr<gpu::Device> device;
  static std::string failure;
  static bool tried = false;
  if (!tried) {
    tried = true;
    const char* name = std::getenv("VKX3D_TEST_DEVICE");
    try {
      device = std::make_unique<gpu::Device>(
          gpu::DeviceOptions{.nameFilter = name ? name : "llvmpipe", .validation = true,
                             .onMessage = gpu::printToStderr});
    } catch (const gpu::Error& e) {
      failure = e.what();
    }
  }
  if (!device && why) *why = failure;
  return device.get();
}

scene::DrawList drawListOf(const std::string& xml) {
  x3d::ParseResult parsed = x3d::parseString(xml, "inline.x3d");
  for (const auto& d : parsed.diagnostics.items) ADD_FAILURE() << d.format();
  return scene::flatten(parsed.scene, {}, parsed.diagnostics);
}

std::string x3dDocument(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<X3D>\n<Scene>\n" + body + "\n</Scene>\n</X3D>\n";
}

std::string allDiagnostics(const x3d::Diagnostics& diagnostics) {
  std::string s;
  for (const auto& item : diagnostics.items) s += item.format() + "\n";
  return s;
}

Flattened flattenXml(const std::string& body, const std::string& fileName,
                     const scene::FlattenOptions& options) {
  Flattened f{x3d::parseString(x3dDocument(body), fileName), {}};
  f.list = scene::flatten(f.parsed.scene, options, f.parsed.diagnostics);
  return f;
}

Flattened flattenFile(const std::filesystem::path& file, const std::string& body) {
  std::ofstream(file) << "<X3D><Scene>" << body << "</Scene></X3D>";
  Flattened f{x3d::parseFile(file.string()), {}};
  EXPECT_TRUE(f.parsed.ok()) << allDiagnostics(f.parsed.diagnostics);
  f.list = scene::flatten(f.parsed.scene, {}, f.parsed.diagnostics);
  return f;
}

image::Image render(const gpu::Device& device, const scene::DrawList& drawList, uint32_t width,
                    uint32_t height, gpu::Shading shading, uint32_t samples,
                    gpu::TextureFilter textureFilter) {
  return gpu::renderOffscreen(device, drawList,
                              {.width = width,
                               .height = height,
                               .shading = shading,
                               .samples = device.supportedSamples(samples),
                               .textureFilter = textureFilter});
}

glm::ivec3 toLevels(glm::vec3 c) {
  glm::vec3 clamped = glm::clamp(c, 0.0f, 1.0f);
  return glm::ivec3(glm::round(clamped * 255.0f));
}

glm::ivec3 pixelAt(const image::Image& img, uint32_t x, uint32_t y) {
  const uint8_t* p = img.pixel(x, y);
  return {p[0], p[1], p[2]};
}

CommandResult runCommand(const std::string& command) {
  CommandResult r{-1, ""};
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) r.output.append(buffer, n);
  int status = pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string sceneFile(const std::string& name) {
  const std::filesystem::path own = std::filesystem::path(VKX3D_SOURCE_DIR) / "scenes" / name;
  if (std::filesystem::exists(own)) return own.string();
  const std::string stem = std::filesystem::path(name).stem().string();
  return (std::filesystem::path(VKX3D_REFS_DIR) / "scenes" / stem / name).string();
}

std::filesystem::path testTempDir(const std::string& suite) {
  auto dir = std::filesystem::temp_directory_path() / suite /
             ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::create_directories(dir);
  return dir;
}

std::string writeFailureImages(const std::string& name, const image::Image& actual,
                               const image::Image& expected) {
  std::filesystem::path dir = std::filesystem::path(VKX3D_BUILD_DIR) / "test-output";
  std::filesystem::create_directories(dir);
  image::writePng((dir / (name + "-actual.png")).string(), actual);
  if (actual.width == expected.width && actual.height == expected.height)
    image::writePng((dir / (name + "-diff.png")).string(), image::differenceImage(actual, expected));
  return dir.string();
}

namespace {

struct JsonReader {
  const std::string& text;
  size_t at = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON at offset " + std::to_string(at) + ": " + what);
  }
  void skipSpace() {
    while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
  }
  // Consumes `c` (after white space) when it is next; says whether it was.
  bool accept(char c) {
    skipSpace();
    if (at < text.size() && text[at] == c) {
      ++at;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!accept(c)) fail(std::string("expected '") + c + "'");
  }
  void appendUtf8(std::string& out, uint32_t cp) {
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += char(0xE0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xF0 | (cp >> 18));
      out += char(0x80 | ((cp >> 12) & 0x3F));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    }
  }
  uint32_t hex4() {
    if (at + 4 > text.size()) fail("short \\u escape");
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) {
      char c = text[at++];
      v <<= 4;
      if (c >= '0' && c <= '9') v |= uint32_t(c - '0');
      else if (c >= 'a' && c <= 'f') v |= uint32_t(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F') v |= uint32_t(c - 'A' + 10);
      else fail("bad \\u escape");
    }
    return v;
  }
  std::string string() {
    expect('"');
    std::string out;
    while (true) {
      if (at >= text.size()) fail("unterminated string");
      char c = text[at++];
      if (c == '"') return out;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (at >= text.size()) fail("unterminated escape");
      char e = text[at++];
      switch (e) {
        case '"': case '\\': case '/': out += e; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          uint32_t cp = hex4();
          // A surrogate pair spells one code point beyond the BMP.
          if (cp >= 0xD800 && cp < 0xDC00 && text.compare(at, 2, "\\u") == 0) {
            at += 2;
            cp = 0x10000 + ((cp - 0xD800) << 10) + (hex4() - 0xDC00);
          }
          appendUtf8(out, cp);
          break;
        }
        default: fail("bad escape");
      }
    }
  }
  JsonValue value() {
    skipSpace();
    if (at >= text.size()) fail("expected a value");
    if (text[at] == '"') return string();
    for (auto [word, v] : {std::pair<const char*, JsonValue>{"null", nullptr}, {"true", true},
                           {"false", false}})
      if (text.compare(at, std::strlen(word), word) == 0) {
        at += std::strlen(word);
        return v;
      }
    const char* begin = text.c_str() + at;
    char* end = nullptr;
    double number = std::strtod(begin, &end);
    if (end == begin) fail("expected a string, number, true, false or null (no nesting)");
    at += size_t(end - begin);
    return number;
  }
};

}  // namespace

std::vector<JsonObject> parseFlatJsonArray(const std::string& text) {
  JsonReader r{text};
  std::vector<JsonObject> objects;
  r.expect('[');
  if (!r.accept(']')) {
    do {
      JsonObject object;
      r.expect('{');
      if (!r.accept('}')) {
        do {
          std::string key = r.string();
          r.expect(':');
          object[key] = r.value();
        } while (r.accept(','));
        r.expect('}');
      }
      objects.push_back(std::move(object));
    } while (r.accept(','));
    r.expect(']');
  }
  r.skipSpace();
  if (r.at != text.size()) r.fail("trailing characters");
  return objects;
}

std::string gzipCompressed(const std::string& text) {
  z_stream z{};
  deflateInit2(&z, 9, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY);  // 16: a gzip header
  std::string out(deflateBound(&z, text.size()) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = uInt(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  if (deflate(&z, Z_FINISH) != Z_STREAM_END) throw std::runtime_error("zlib could not compress");
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

}  // namespace testing_support
