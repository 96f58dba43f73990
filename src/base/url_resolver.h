// The one place where a url that a scene names (Inline, EXTERNPROTO, ImageTexture, a FontStyle
// font file, later Script) becomes a file to read. Relative urls are relative to the file that
// names them; web urls (http:, https:, data: and any other scheme but file:) are not read,
// since vkx3d reads no network. With a root (--root DIR), no file outside DIR is read: the
// check is made on the canonical path, after `..` and symlinks are resolved, so neither an
// absolute path, a `../` escape nor a symlink out of DIR gets past it.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace base {

struct ResolvedUrl {
  enum class Kind {
    File,     // `path` is the file to read
    Web,      // a web url or another scheme: not read
    Empty,    // an empty url
    Outside,  // the file lies outside the root: not read
  } kind = Kind::Empty;
  std::string path;       // the file as joined to the naming file's folder (for messages)
  std::string canonical;  // the same, with `..` and symlinks resolved (to tell files apart)
  bool ok() const { return kind == Kind::File; }
  // Why it is not read, for a warning: "a web url, not read", "outside --root /srv; not read".
  std::string why(const std::string& rootShown) const;
};

class UrlResolver {
 public:
  UrlResolver() = default;  // any local file may be read
  // Only files under `root` (made canonical here; it must exist).
  explicit UrlResolver(const std::filesystem::path& root);

  ResolvedUrl resolve(std::string_view url, const std::string& namingFile) const;
  // A file name that is not a url (a font file named by FontStyle.family): relative to the
  // naming file, held to the root like a url.
  ResolvedUrl resolvePath(const std::string& file, const std::string& namingFile) const;
  bool restricted() const { return !root_.empty(); }
  const std::string& rootShown() const { return rootShown_; }  // as the user gave it

 private:
  std::filesystem::path root_;  // canonical; empty: no restriction
  std::string rootShown_;
};

}  // namespace base
