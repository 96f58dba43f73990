// Writes the frames of an offscreen render: one PNG, numbered PNGs from a pattern
// (out_%04d.png), or a video piped to ffmpeg (.mp4, .webm). Encoding runs on a worker
// thread, so frame k is encoded and written while frame k+1 renders.
#pragma once
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "image/image.h"

// `pattern` with its %d, %4d or %04d replaced by `index`.
std::string framePath(const std::string& pattern, uint32_t index);

// Whether `output` already holds the whole of what `frames` frames (0: one picture) would
// write: a picture file, or a pattern's last frame (frames are written in order, each by a
// rename, so a killed run leaves none half written). A video or stdout ("-") is never
// complete: ffmpeg's file is written as it goes. For --skip-existing.
bool outputComplete(const std::string& output, uint32_t frames);

// The full path of an executable found on PATH, or "".
std::string findOnPath(const std::string& program);

class FrameWriter {
 public:
  // Opens the output; nullptr with *error set when it cannot (no ffmpeg for a video, say).
  static std::unique_ptr<FrameWriter> open(const std::string& output, uint32_t width,
                                           uint32_t height, double fps, std::string* error);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues frame `index`; waits while the worker is two frames behind (bounded memory).
  void push(image::Image frame, uint32_t index);
  // Waits for every queued frame; false with *error set if any write failed.
  bool finish(std::string* error);
  // Seconds the worker spent encoding and writing (--stats); complete after finish().
  double encodeSeconds() const { return encodeSeconds_; }

 private:
  FrameWriter() = default;
  void work();
  bool write(const image::Image& frame, uint32_t index);

  std::string output_;
  bool pattern_ = false;
  FILE* video_ = nullptr;  // the pipe into ffmpeg
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<image::Image, uint32_t>> queue_;
  bool closing_ = false;
  std::string error_;
  double encodeSeconds_ = 0;  // written by the worker only
  std::thread worker_;
};
