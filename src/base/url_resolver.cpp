#include "base/url_resolver.h"

#include <cctype>

namespace base {
namespace {

// RFC 3986: scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":". One letter is a Windows
// drive (C:\textures\a.png), read as a path.
bool hasScheme(std::string_view url) {
  size_t colon = url.find(':');
  if (colon == std::string_view::npos || colon < 2 || !std::isalpha(static_cast<unsigned char>(url[0])))
    return false;
  for (size_t i = 1; i < colon; ++i) {
    const unsigned char c = static_cast<unsigned char>(url[i]);
    if (!std::isalnum(c) && c != '+' && c != '-' && c != '.') return false;
  }
  return true;
}

}  // namespace

std::string ResolvedUrl::why(const std::string& rootShown) const {
  switch (kind) {
    case Kind::File: return "";
    case Kind::Web: return "not a local file";
    case Kind::Empty: return "an empty url";
    case Kind::Outside: return "outside --root " + rootShown + "; not read";
  }
  return "";
}

UrlResolver::UrlResolver(const std::filesystem::path& root)
    : root_(std::filesystem::canonical(root)), rootShown_(root.string()) {}

ResolvedUrl UrlResolver::resolve(std::string_view url, const std::string& namingFile) const {
  if (url.starts_with("file://")) url.remove_prefix(7);
  else if (url.starts_with("file:")) url.remove_prefix(5);
  else if (hasScheme(url)) return {.kind = ResolvedUrl::Kind::Web};  // http:, https:, data:, urn:...
  return resolvePath(std::string(url), namingFile);
}

ResolvedUrl UrlResolver::resolvePath(const std::string& file, const std::string& namingFile) const {
  if (file.empty()) return {.kind = ResolvedUrl::Kind::Empty};
  std::filesystem::path path(file);
  if (path.is_relative()) path = std::filesystem::path(namingFile).parent_path() / path;
  std::error_code ec;
  std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
  ResolvedUrl out{.kind = ResolvedUrl::Kind::File,
                  .path = path.string(),
                  .canonical = ec ? path.lexically_normal().string() : canonical.string()};
  if (!root_.empty()) {
    // Without a canonical path (a component unreadable) nothing proves it lies inside.
    std::filesystem::path inside = ec ? std::filesystem::path("..") : canonical.lexically_relative(root_);
    if (inside.empty() || *inside.begin() == "..") out.kind = ResolvedUrl::Kind::Outside;
  }
  return out;
}

}  // namespace base
