#include "app/frame_writer.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <regex>

#include "image/png.h"
#include "app/options.h"

namespace {

const std::regex kNumber("%(0?)([0-9]*)d");

// For sh -c: 'text' with each ' written as '\''.
std::string shellQuoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string framePath(const std::string& pattern, uint32_t index) {
  std::smatch m;
  if (!std::regex_search(pattern, m, kNumber)) return pattern;
  std::string digits = std::to_string(index);
  size_t width = m[2].length() ? std::stoul(m[2].str()) : 0;
  if (digits.size() < width) digits.insert(0, width - digits.size(), m[1].length() ? '0' : ' ');
  return m.prefix().str() + digits + m.suffix().str();
}

bool outputComplete(const std::string& output, uint32_t frames) {
  if (output == "-" || isVideoOutput(output)) return false;
  const std::string last = isFramePattern(output) ? framePath(output, std::max(frames, 1u) - 1) : output;
  struct stat info;
  return ::stat(last.c_str(), &info) == 0 && S_ISREG(info.st_mode) && info.st_size > 0;
}

std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string dirs = path;
  size_t start = 0;
  while (start <= dirs.size()) {
    size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    std::string candidate = dirs.substr(start, end - start);
    candidate = (candidate.empty() ? "." : candidate) + "/" + program;
    struct stat st{};
    if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(candidate.c_str(), X_OK) == 0)
      return candidate;
    start = end + 1;
  }
  return "";
}

std::unique_ptr<FrameWriter> FrameWriter::open(const std::string& output, uint32_t width,
                                               uint32_t height, double fps, std::string* error) {
  std::unique_ptr<FrameWriter> w(new FrameWriter());
  w->output_ = output;
  w->pattern_ = isFramePattern(output);
  if (isVideoOutput(output)) {
    std::string ffmpeg = findOnPath("ffmpeg");
    if (ffmpeg.empty()) {
      *error = "writing '" + output + "' needs ffmpeg, which is not on PATH (Debian: apt-get install "
               "ffmpeg); or write PNG frames with a pattern such as out_%04d.png";
      return nullptr;
    }
    // rgb24 frames in; yuv420p out (what players expect), padded to even sizes as it needs.
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.6g", fps);
    std::string command = shellQuoted(ffmpeg) + " -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
                          std::to_string(width) + "x" + std::to_string(height) + " -r " + rate +
                          " -i - -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -pix_fmt yuv420p " +
                          shellQuoted(output);
    signal(SIGPIPE, SIG_IGN);  // ffmpeg exiting early must fail the write, not kill vkx3d
    w->video_ = popen(command.c_str(), "w");
    if (!w->video_) {
      *error = "cannot start ffmpeg: " + std::string(std::strerror(errno));
      return nullptr;
    }
  }
  w->worker_ = std::thread([raw = w.get()] { raw->work(); });
  return w;
}

FrameWriter::~FrameWriter() {
  std::string ignored;
  finish(&ignored);
}

void FrameWriter::push(image::Image frame, uint32_t index) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < 2; });
  queue_.emplace_back(std::move(frame), index);
  changed_.notify_all();
}

bool FrameWriter::finish(std::string* error) {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    changed_.notify_all();
  }
  if (worker_.joinable()) worker_.join();
  if (video_) {
    int status = pclose(video_);
    video_ = nullptr;
    if (status != 0 && error_.empty()) error_ = "ffmpeg failed writing '" + output_ + "'";
  }
  *error = error_;
  return error_.empty();
}

void FrameWriter::work() {
  for (;;) {
    std::pair<image::Image, uint32_t> item;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;
      item = std::move(queue_.front());
      queue_.pop_front();
      changed_.notify_all();
    }
    bool failed;
    {
      std::lock_guard lock(mutex_);
      failed = !error_.empty();
    }
    const auto start = std::chrono::steady_clock::now();
    const bool written = failed || write(item.first, item.second);
    encodeSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!written) {
      std::lock_guard lock(mutex_);
      if (error_.empty()) error_ = "cannot write '" + (pattern_ ? framePath(output_, item.second) : output_) +
                                   "': " + std::strerror(errno);
    }
  }
}

bool FrameWriter::write(const image::Image& frame, uint32_t index) {
  if (video_) return std::fwrite(frame.rgb.data(), 1, frame.rgb.size(), video_) == frame.rgb.size();
  // By extension (.png, .jpg, .jpeg); "-" streams the frames' PNGs one after another to
  // stdout (ffmpeg -f image2pipe reads that).
  return image::writeImage(pattern_ ? framePath(output_, index) : output_, frame);
}
