#include "image/png.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "image/icc.h"
#include "image/png_encode.h"

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#include <stb_image.h>
#include <stb_image_write.h>

namespace image {

// PNGs come from encodePng (png_encode.h: a 1920x1080 picture in 6 to 14 ms on two cores,
// where stb_image_write took 90 to 150 ms even with zlib's fastest level under it); stb
// writes JPEGs and reads both.
namespace {

bool writeAll(int fd, const std::vector<uint8_t>& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += size_t(n);
  }
  return true;
}

// Opens (creating or truncating) the file at path and writes every byte.
bool writeNamed(const std::string& path, const std::vector<uint8_t>& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return false;
  const bool ok = writeAll(fd, bytes);
  return ::close(fd) == 0 && ok;
}

// Out of memory gives nullopt: the picture is not written.
std::optional<std::vector<uint8_t>> encodedPng(const Image& img) {
  try {
    return encodePng(img);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

enum class Linked { Yes, No, Unsupported };

// Linux: the bytes go to an unnamed file (O_TMPFILE) in the picture's directory, which gets
// its name only once it is complete. A run killed while writing leaves nothing behind, where
// a named temporary file would stay (kill -9 runs no clean-up).
Linked writeUnnamedThenLink(const std::string& path, const std::vector<uint8_t>& bytes) {
#ifdef O_TMPFILE
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (fd < 0) return Linked::Unsupported;  // a filesystem without O_TMPFILE, or no such dir
  const std::string self = "/proc/self/fd/" + std::to_string(fd);
  auto linkAs = [&](const std::string& name) {
    return ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0;
  };
  Linked result = Linked::No;
  if (writeAll(fd, bytes)) {
    if (linkAs(path)) {
      result = Linked::Yes;  // a new picture is named in one step
    } else if (errno == EEXIST) {
      // A picture replaced: link cannot overwrite, so a named temporary file exists only
      // between these two calls.
      const std::string temporary = path + ".tmp" + std::to_string(::getpid());
      std::remove(temporary.c_str());
      if (linkAs(temporary)) {
        if (std::rename(temporary.c_str(), path.c_str()) == 0) result = Linked::Yes;
        else std::remove(temporary.c_str());
      }
    } else {
      result = Linked::Unsupported;  // no /proc, say: written the portable way instead
    }
  }
  ::close(fd);
  return result;
#else
  (void)path, (void)bytes;
  return Linked::Unsupported;
#endif
}

// Written whole or not at all: a run that fails or is killed midway never leaves a partial
// image, and a reader never sees half a file (--skip-existing trusts a picture that is there).
// Where O_TMPFILE is missing, through a temporary file OUT.tmpPID renamed over OUT.
bool writeWhole(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::error_code error;
  using std::filesystem::file_type;
  const file_type type = std::filesystem::status(path, error).type();
  if (type == file_type::fifo || type == file_type::character || type == file_type::block) {
    // A FIFO or a device named like a picture is written into, never replaced by a file.
    return writeNamed(path, bytes);
  }
  const Linked linked = writeUnnamedThenLink(path, bytes);
  if (linked != Linked::Unsupported) return linked == Linked::Yes;
  const std::string temporary = path + ".tmp" + std::to_string(::getpid());
  bool ok = writeNamed(temporary, bytes);
  if (ok) ok = std::rename(temporary.c_str(), path.c_str()) == 0;
  if (!ok) std::remove(temporary.c_str());
  return ok;
}

}  // namespace

bool writePng(const std::string& path, const Image& img) {
  const std::optional<std::vector<uint8_t>> png = encodedPng(img);
  return png && writeWhole(path, *png);
}

FileFormat formatForPath(const std::string& path) {
  if (path == "-") return FileFormat::Png;
  std::string lower;
  for (char c : path) lower += char(std::tolower(static_cast<unsigned char>(c)));
  auto endsWith = [&](std::string_view suffix) {
    return lower.size() >= suffix.size() &&
           lower.compare(lower.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (endsWith(".png")) return FileFormat::Png;
  if (endsWith(".jpg") || endsWith(".jpeg")) return FileFormat::Jpeg;
  return FileFormat::Unknown;
}

bool writeJpeg(const std::string& path, const Image& img, int quality) {
  std::vector<uint8_t> jpeg;
  auto append = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
  };
  try {
    if (!stbi_write_jpg_to_func(append, &jpeg, int(img.width), int(img.height), 3, img.rgb.data(), quality))
      return false;
  } catch (const std::exception&) {  // out of memory: not written
    return false;
  }
  return writeWhole(path, jpeg);
}

bool writeImage(const std::string& path, const Image& img) {
  if (path == "-") {
    const std::optional<std::vector<uint8_t>> png = encodedPng(img);
    // Whatever stdio holds for stdout goes first, then the picture, unbuffered.
    return png && std::fflush(stdout) == 0 && writeAll(STDOUT_FILENO, *png);
  }
  if (formatForPath(path) == FileFormat::Jpeg) return writeJpeg(path, img);
  return writePng(path, img);
}

std::optional<Image> readPng(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) return std::nullopt;
  Image img{uint32_t(w), uint32_t(h), std::vector<uint8_t>(size_t(w) * h * 3)};
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    const stbi_uc* p = data + i * 4;
    for (int c = 0; c < 3; ++c) img.rgb[i * 3 + c] = uint8_t((p[c] * p[3] + 127) / 255);
  }
  stbi_image_free(data);
  return img;
}

std::optional<Texels> readTexels(const std::string& path, std::string* why) {
  // Only regular files of a sane size: an ifstream opens a directory and then throws on read,
  // and a url like /dev/zero or a FIFO would read forever.
  constexpr uintmax_t kMaxTextureFile = 512u << 20;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    if (why) *why = "it is a directory";
    return std::nullopt;
  }
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    if (why) *why = "not a regular file";
    return std::nullopt;
  }
  if (uintmax_t size = std::filesystem::file_size(path, ec); !ec && size > kMaxTextureFile) {
    if (why) *why = "larger than 512 MiB";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (why) *why = std::strerror(errno);
    return std::nullopt;
  }
  std::vector<uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decodeTexels(file, why);
}

std::optional<Texels> decodeTexels(std::span<const uint8_t> file, std::string* why) {
  if (file.size() > size_t(INT32_MAX)) {  // stb's length is an int
    if (why) *why = "larger than 2 GiB";
    return std::nullopt;
  }
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load_from_memory(file.data(), int(file.size()), &w, &h, &channels, 4);
  if (!data) {
    if (why) *why = stbi_failure_reason() ? stbi_failure_reason() : "unreadable";
    return std::nullopt;
  }
  Texels t{uint32_t(w), uint32_t(h), uint32_t(channels),
           std::vector<uint8_t>(data, data + size_t(w) * h * 4)};
  stbi_image_free(data);
  if (channels >= 3) convertToSrgb(embeddedIccProfile(file), t.rgba);
  return t;
}

}  // namespace image
