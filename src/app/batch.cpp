#include "app/batch.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <new>
#include <sstream>
#include <thread>

#include "app/frame_writer.h"
#include "gpu/device.h"
#include "gpu/offscreen.h"
#include "scene/world.h"
#include "app/sequence.h"
#include "app/stats.h"

bool splitBatchLine(const std::string& line, std::vector<std::string>& words, std::string* error) {
  words.clear();
  size_t i = 0;
  while (i < line.size()) {
    char c = line[i];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '#') {
      break;
    } else if (c == '"' || c == '\'') {
      size_t end = line.find(c, i + 1);
      if (end == std::string::npos) {
        *error = std::string("unterminated ") + c + " quote";
        return false;
      }
      words.push_back(line.substr(i + 1, end - i - 1));
      i = end + 1;
    } else {
      size_t end = line.find_first_of(" \t\r", i);
      if (end == std::string::npos) end = line.size();
      words.push_back(line.substr(i, end - i));
      i = end;
    }
  }
  return true;
}

bool readBatchList(const Options& base, const std::string& list, std::vector<BatchJob>& jobs,
                   std::string* error) {
  std::ifstream file;
  std::istream* in = &std::cin;
  std::filesystem::path folder;  // what relative paths are relative to; empty: the working directory
  if (list != "-") {
    std::error_code ec;
    if (std::filesystem::is_directory(list, ec)) {
      *error = "cannot read the batch list '" + list + "': it is a directory";
      return false;
    }
    file.open(list);
    if (!file) {
      *error = "cannot read the batch list '" + list + "': " + std::strerror(errno);
      return false;
    }
    in = &file;
    folder = std::filesystem::path(list).parent_path();
  }
  const std::string name = list == "-" ? "<stdin>" : list;
  auto resolve = [&](const std::string& path) {
    if (folder.empty() || std::filesystem::path(path).is_absolute()) return path;
    return (folder / path).string();
  };
  std::string line;
  for (size_t number = 1; std::getline(*in, line); ++number) {
    std::vector<std::string> words;
    BatchJob job{.options = base, .where = name + ":" + std::to_string(number)};
    if (!splitBatchLine(line, words, &job.error)) {
      jobs.push_back(std::move(job));
      continue;
    }
    if (words.empty()) continue;  // blank or a comment
    ParsedOptions parsed = parseBatchLine(base, words);
    job.options = std::move(parsed.options);
    job.error = std::move(parsed.error);
    job.options.scene = resolve(job.options.scene);
    job.options.output = resolve(job.options.output);
    jobs.push_back(std::move(job));
  }
  if (in->bad()) {
    *error = "cannot read the batch list '" + name + "': " + std::strerror(errno);
    return false;
  }
  return true;
}

namespace {

// One scene parsed, animated to its time and flattened: what a worker hands the GPU thread.
struct Prepared {
  int code = kExitOk;    // not kExitOk: skip it
  std::string messages;  // its diagnostics, printed in job order
  std::unique_ptr<scene::World> world;
  PhaseTimes times;
};

std::unique_ptr<Prepared> prepare(const BatchJob& job) {
  auto p = std::make_unique<Prepared>();
  const Options& o = job.options;
  if (!job.error.empty()) {
    p->code = kExitUsage;
    p->messages = job.where + ": error: " + job.error + "\n";
    return p;
  }
  try {
    // As for one scene (main.cpp): only a sequence flattens again and needs the cache's copies.
    p->world = scene::World::loadFile(o.scene, worldSettings(o));
    p->times.parse = p->world->parseSeconds();
    p->times.flatten = p->world->flattenSeconds();
    for (const x3d::Diagnostic& d : p->world->diagnostics().items)
      if (!o.quiet || d.severity == x3d::Severity::Error) p->messages += d.format() + "\n";
    if (!p->world->ok()) p->code = kExitSceneError;
  } catch (const std::bad_alloc&) {
    p->code = kExitSceneError;
    p->messages += "vkx3d: error: " + o.scene + ": out of memory while reading the scene (see "
                   "--max-triangles and --max-instances)\n";
  } catch (const std::exception& e) {
    p->code = kExitInternal;
    p->messages += "vkx3d: error: " + o.scene + ": internal error: " + e.what() + "\n";
  }
  if (p->code != kExitOk) p->world.reset();  // nothing of it is needed any more
  return p;
}

// Workers take jobs in order and prepare at most `ahead` scenes beyond the one the GPU thread
// is on, so memory stays bounded however long the batch is.
class Preparer {
 public:
  Preparer(const std::vector<BatchJob>& jobs, size_t workers) : jobs_(jobs), slots_(jobs.size()) {
    ahead_ = workers + 1;
    for (size_t i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
  }
  ~Preparer() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    for (std::thread& t : threads_) t.join();
  }
  // Waits for job i (taken in order 0, 1, 2 ...).
  std::unique_ptr<Prepared> take(size_t i) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return slots_[i] != nullptr; });
    taken_ = i + 1;
    changed_.notify_all();
    return std::move(slots_[i]);
  }

 private:
  void work() {
    for (;;) {
      size_t i;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return stop_ || next_ >= jobs_.size() || next_ < taken_ + ahead_; });
        if (stop_ || next_ >= jobs_.size()) return;
        i = next_++;
      }
      std::unique_ptr<Prepared> p = prepare(jobs_[i]);
      {
        std::lock_guard lock(mutex_);
        slots_[i] = std::move(p);
      }
      changed_.notify_all();
    }
  }

  const std::vector<BatchJob>& jobs_;
  std::vector<std::unique_ptr<Prepared>> slots_;
  size_t ahead_ = 1, next_ = 0, taken_ = 0;
  bool stop_ = false;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::thread> threads_;
};

void printError(const std::string& message) { std::cerr << "vkx3d: error: " << message << "\n"; }

}  // namespace

int runBatch(const Options& o) {
  const auto start = Clock::now();
  std::vector<BatchJob> jobs;
  if (!o.batchList.empty()) {
    std::string error;
    if (!readBatchList(o, o.batchList, jobs, &error)) return printError(error), kExitUsage;
  } else {
    Options base = o;
    base.jobs.clear();  // each job's copy of the options without the whole list
    for (const auto& [scenePath, output] : o.jobs) {
      BatchJob job{.options = base};
      job.options.scene = scenePath;
      job.options.output = output;
      jobs.push_back(std::move(job));
    }
  }
  if (jobs.empty()) {  // nothing to render: no device start either
    if (!o.quiet) std::cerr << "vkx3d: batch: no scenes in '" << o.batchList << "'\n";
    return kExitOk;
  }
  size_t skipped = 0;
  if (o.skipExisting) {  // a bad LIST line stays, to be reported in its turn
    skipped = size_t(std::erase_if(jobs, [](const BatchJob& job) {
      return job.error.empty() && outputComplete(job.options.output, job.options.frames);
    }));
    if (!o.quiet && skipped)
      std::cerr << "vkx3d: batch: " << skipped << " scene(s) skipped, their outputs exist (--skip-existing)\n";
    if (jobs.empty()) return kExitOk;
  }
  std::vector<int> codes(jobs.size(), kExitOk);
  const size_t cores = std::max(1u, std::thread::hardware_concurrency());
  // One core stays with the GPU thread (and lavapipe's own threads); more than 4 parsers
  // rarely pay off.
  Preparer preparer(jobs, std::clamp<size_t>(cores - 1, 1, 4));

  // The device starts, and the command line's first pipeline is made, while the first scenes
  // are parsed.
  PhaseTimes total;
  std::unique_ptr<gpu::Device> device;
  std::unique_ptr<gpu::OffscreenContext> context;
  try {
    OffscreenGpu gpu = startOffscreen(o);
    total.device = gpu.deviceSeconds;
    total.pipelines = gpu.pipelineSeconds;
    device = std::move(gpu.device);
    context = std::move(gpu.context);
  } catch (const gpu::Error& e) {
    return printError(e.what()), kExitDeviceError;
  }

  // Scenes whose pictures are still being encoded: up to one per core, oldest first.
  struct Pending {
    std::unique_ptr<FrameWriter> writer;
    size_t index;
    PhaseTimes times;
  };
  std::deque<Pending> pending;
  auto retire = [&] {
    Pending& p = pending.front();
    std::string error;
    if (!p.writer->finish(&error)) {
      printError(error);
      codes[p.index] = kExitOutputError;
    }
    p.times.png = p.writer->encodeSeconds();
    if (o.stats) printPhaseTimes(std::cerr, p.times, jobs[p.index].options.scene);
    total += p.times;
    pending.pop_front();
  };

  for (size_t i = 0; i < jobs.size(); ++i) {
    std::unique_ptr<Prepared> p = preparer.take(i);
    std::cerr << p->messages;
    if (p->code != kExitOk) {
      codes[i] = p->code;
      continue;
    }
    const Options& so = jobs[i].options;
    std::string error;
    std::unique_ptr<FrameWriter> writer =
        FrameWriter::open(so.output, so.width * (so.shadingAll ? 3 : 1), so.height, so.fps, &error);
    if (!writer) {
      printError(so.scene + ": " + error);
      codes[i] = kExitUsage;
      continue;
    }
    try {
      codes[i] = renderFrames(so, *device, *context, *p->world, *writer, p->times, /*progress=*/false);
    } catch (const gpu::Error& e) {
      printError(so.scene + ": " + e.what());
      codes[i] = kExitDeviceError;
    } catch (const std::bad_alloc&) {
      printError(so.scene + ": out of memory while rendering");
      codes[i] = kExitDeviceError;
    }
    pending.push_back({std::move(writer), i, p->times});
    p.reset();  // the scene's memory goes before the next one is taken
    if (pending.size() > cores) retire();
  }
  // The device is torn down while the last pictures are encoded.
  context.reset();  // writes the pipeline cache
  const uint32_t validationMessages = device->validationMessages();
  device.reset();
  while (!pending.empty()) retire();

  const size_t failed = size_t(std::count_if(codes.begin(), codes.end(), [](int c) { return c != kExitOk; }));
  int code = failed ? *std::find_if(codes.begin(), codes.end(), [](int c) { return c != kExitOk; })
                    : kExitOk;
  if (o.validation && validationMessages > 0) {
    printError(std::to_string(validationMessages) + " Vulkan validation message(s)");
    if (code == kExitOk) code = kExitDeviceError;
  }
  const double seconds = secondsSince(start);
  if (o.stats) printPhaseTimes(std::cerr, total, "total");
  if (failed)
    std::cerr << "vkx3d: batch: " << failed << " of " << jobs.size() << " scenes failed\n";
  else if (!o.quiet)
    std::cerr << "vkx3d: batch: " << jobs.size() << " scenes in " << seconds << " s ("
              << jobs.size() / seconds << " scenes/s)\n";
  return code;
}
