// Tells when a file changed on disk (Linux inotify), for the window's automatic reload. It
// watches the file's folder, not the file: editors often save by writing a new file and
// renaming it over the old one, which a watch on the old inode would miss.
#pragma once
#include <string>

class FileWatch {
 public:
  explicit FileWatch(const std::string& path);  // inactive (changed() always false) on failure
  ~FileWatch();
  FileWatch(const FileWatch&) = delete;
  FileWatch& operator=(const FileWatch&) = delete;

  bool active() const { return fd_ >= 0; }
  // True when the file was written or renamed into place since the last call. Never blocks.
  bool changed();

 private:
  int fd_ = -1;
  std::string name_;  // the file name within the watched folder
};
