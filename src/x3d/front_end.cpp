#include "x3d/front_end.h"

#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "base/huge_pages.h"
#include "x3d/classic_front_end.h"
#include "x3d/gltf_front_end.h"
#include "x3d/json_front_end.h"
#include "x3d/xml_front_end.h"

namespace x3d::detail {
namespace {

// The most a file may be, read or inflated: a regular file's size is known up front, anything
// else (a pipe, /dev/zero) stops at the smaller limit so an endless stream cannot eat memory.
constexpr size_t kMaxFileBytes = size_t(1) << 30;
constexpr size_t kMaxStreamBytes = size_t(64) << 20;

std::string_view afterByteOrderMarkAndSpace(std::string_view s) {
  if (s.starts_with("\xEF\xBB\xBF")) s.remove_prefix(3);
  while (!s.empty() && (s[0] == ' ' || s[0] == '\t' || s[0] == '\r' || s[0] == '\n')) s.remove_prefix(1);
  return s;
}

// gzip (RFC 1952) through zlib, every member of it (concatenated .gz files are one file),
// stopping past kMaxFileBytes of output: a small file that inflates without end (a "gzip
// bomb") is refused, not followed. "" on success, else why.
std::string inflateGzip(const std::string& compressed, std::string& out) {
  if (compressed.size() > UINT32_MAX) return "it is larger than 4 GiB";  // zlib's avail_in
  z_stream z{};
  if (inflateInit2(&z, 15 + 16) != Z_OK) return "zlib could not start";  // 16: gzip header
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  z.avail_in = uInt(compressed.size());
  // Inflated in place into room for the most a file may be: the room is address space until
  // written (new char[] leaves it untouched), so nothing is copied as the output grows, and a
  // bomb costs one pass over 1 GiB. The text is copied out once at the end.
  const size_t room = kMaxFileBytes + 1;
  std::unique_ptr<char[]> inflated(new char[room]);
  adviseHugePages(inflated.get(), room);
  z.next_out = reinterpret_cast<Bytef*>(inflated.get());
  z.avail_out = uInt(std::min(room, size_t(UINT32_MAX)));
  int status = Z_OK;
  for (;;) {
    status = inflate(&z, Z_NO_FLUSH);
    // total_out restarts at each member: what counts is how much of the room is written.
    if (size_t(reinterpret_cast<char*>(z.next_out) - inflated.get()) > kMaxFileBytes) {
      inflateEnd(&z);
      return "it inflates to more than 1 GiB; not read";
    }
    if (status == Z_STREAM_END && z.avail_in > 0) {  // the next member
      inflateReset(&z);
      continue;
    }
    if (status != Z_OK) break;
  }
  const size_t size = size_t(reinterpret_cast<char*>(z.next_out) - inflated.get());
  if (status == Z_STREAM_END) out.assign(inflated.get(), size);
  std::string why = status == Z_STREAM_END ? ""
                    : status == Z_DATA_ERROR
                        ? std::string("the gzip data is corrupt") + (z.msg ? std::string(" (") + z.msg + ")" : "")
                        : "the gzip stream is truncated";  // Z_BUF_ERROR: the input ended early
  inflateEnd(&z);
  return why;
}

}  // namespace

Encoding encodingOf(std::string_view bytes) {
  if (bytes.size() >= 2 && uint8_t(bytes[0]) == 0x1f && uint8_t(bytes[1]) == 0x8b) return Encoding::Gzip;
  if (bytes.starts_with("glTF")) return Encoding::Glb;
  std::string_view s = afterByteOrderMarkAndSpace(bytes);
  if (s.starts_with("<")) return Encoding::Xml;
  if (s.starts_with("#X3D")) return Encoding::ClassicVrml;
  if (s.starts_with("#VRML V2.0")) return Encoding::Vrml97;
  if (s.starts_with("#VRML V1.0")) return Encoding::Vrml1;
  if (s.starts_with("{")) return Encoding::Json;
  return Encoding::Unknown;
}

std::optional<syntax::Document> readDocument(std::string&& text, const std::string& fileName,
                                             const base::UrlResolver& urls, Diagnostics& diagnostics,
                                             Severity severity) {
  auto refuse = [&](std::string message) -> std::optional<syntax::Document> {
    diagnostics.add({fileName, 1}, severity, std::move(message));
    return std::nullopt;
  };
  Encoding encoding = encodingOf(text);
  if (encoding == Encoding::Gzip) {
    std::string inflated;
    if (std::string why = inflateGzip(text, inflated); !why.empty())
      return refuse("a gzip-compressed file, but " + why);
    if (encodingOf(inflated) == Encoding::Gzip) return refuse("gzip inside gzip; not read");
    text = std::move(inflated);
    encoding = encodingOf(text);
  }
  switch (encoding) {
    case Encoding::ClassicVrml:
      return readClassic(std::move(text), fileName, diagnostics, severity, false);
    case Encoding::Vrml97:
      return readClassic(std::move(text), fileName, diagnostics, severity, true);
    case Encoding::Glb:
      return readGltf(std::move(text), fileName, urls, diagnostics, severity);
    case Encoding::Vrml1:
      return refuse("this file is VRML 1.0, which neither X3D nor vkx3d reads");
    case Encoding::Json:
      // Every X3D JSON file has the key "X3D"; a glTF file has "asset" and (nearly always)
      // not that string, so the cheap test spares parsing a large .gltf twice.
      if (text.find("\"X3D\"") == std::string::npos && text.find("\"asset\"") != std::string::npos)
        return readGltf(std::move(text), fileName, urls, diagnostics, severity);
      return readJson(std::move(text), fileName, diagnostics, severity);
    default:  // XML, or what tinyxml2 will say is not XML
      return readXml(std::move(text), fileName, diagnostics, severity);
  }
}

bool readSceneFile(const std::string& path, std::string& text, Diagnostics& diagnostics,
                   Severity severity) {
  auto report = [&](std::string message) {
    diagnostics.add({path, 0}, severity, std::move(message));
    return false;
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return report("cannot open file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) return report(std::string("cannot open file: ") + std::strerror(errno));
  const bool regular = std::filesystem::is_regular_file(path, ec);
  const size_t limit = regular ? kMaxFileBytes : kMaxStreamBytes;
  auto tooLarge = [&] {
    return report(std::string("the file is larger than ") +
                  (regular ? "1 GiB" : "64 MiB (not a regular file)") + "; not read");
  };
  text.clear();
  if (regular) {
    uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > limit) return tooLarge();
    if (!ec) {
      text.reserve(static_cast<size_t>(size));
      adviseHugePages(text.data(), text.capacity());
    }
  }
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<size_t>(in.gcount()));
    if (text.size() > limit) return tooLarge();
  }
  return true;
}

}  // namespace x3d::detail
