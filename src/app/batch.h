// Batch mode: many scenes rendered by one process that keeps the device, the pipelines and the
// target. Scenes are parsed and flattened on worker threads (a few ahead, no more) while the
// GPU renders, and their PNGs are encoded in parallel on the writers' threads. A scene that
// fails is reported and skipped; the rest still render (README "Batch mode").
#pragma once
#include <string>
#include <vector>

#include "app/options.h"

struct BatchJob {
  Options options;    // the scene, its output and its options
  std::string where;  // "LIST:N" for a LIST line, empty for a command-line pair
  std::string error;  // a LIST line that could not be read: reported in its turn, not rendered
};

// A LIST line's words: blanks separate them, "..." or '...' quote a word with blanks (no
// escapes), and a word starting with # begins a comment to the end of the line. False with
// *error set for an unterminated quote.
bool splitBatchLine(const std::string& line, std::vector<std::string>& words, std::string* error);

// The jobs of LIST ("-": stdin) on top of `base`. Blank and comment lines are skipped; relative
// paths are relative to LIST's folder (to the working directory for stdin). False with *error
// set only when LIST itself cannot be read; a bad line becomes a job with its error.
bool readBatchList(const Options& base, const std::string& list, std::vector<BatchJob>& jobs,
                   std::string* error);

// Renders o.jobs or o.batchList. The exit code is 0 when every scene rendered, else the code a
// single render of the first failed scene (in LIST order) would have exited with: 1 a bad LIST
// line, 2 a scene error, 3 a device error, 4 an unwritable output; an unreadable LIST is 1, and
// no device at all is 3 before anything renders.
int runBatch(const Options& o);
