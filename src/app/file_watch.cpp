#include "app/file_watch.h"

#include <filesystem>

#ifdef __linux__
#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#endif

FileWatch::FileWatch(const std::string& path) {
#ifdef __linux__
  std::filesystem::path p(path);
  name_ = p.filename().string();
  std::string folder = p.has_parent_path() ? p.parent_path().string() : ".";
  fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ < 0) return;
  if (inotify_add_watch(fd_, folder.c_str(), IN_CLOSE_WRITE | IN_MOVED_TO) < 0) {
    close(fd_);
    fd_ = -1;
  }
#else
  (void)path;
#endif
}

FileWatch::~FileWatch() {
#ifdef __linux__
  if (fd_ >= 0) close(fd_);
#endif
}

bool FileWatch::changed() {
  bool ours = false;
#ifdef __linux__
  if (fd_ < 0) return false;
  alignas(inotify_event) char buffer[4096];
  for (;;) {
    ssize_t n = read(fd_, buffer, sizeof buffer);
    if (n <= 0) break;  // EAGAIN: nothing more queued
    for (char* p = buffer; p < buffer + n;) {
      auto* event = reinterpret_cast<inotify_event*>(p);
      if (event->len && name_ == event->name) ours = true;
      p += sizeof(inotify_event) + event->len;
    }
  }
#endif
  return ours;
}
