// Ending a one-scene offscreen render without tearing it down. Once the picture is written
// nothing is left to do but free memory and destroy Vulkan objects, which the kernel does
// faster at exit: lavapipe's device teardown joins its threads and frees its compiled shaders,
// and the parsed scene and DrawList are many small blocks. The pipeline cache is saved first.
// Only without --validation: the validation layer checks that every object was destroyed.
#pragma once

// main() calls it first thing, for the --stats wall time printed at the early exit.
void noteProcessStart();

// Flushes stdout and stderr (and prints the --stats wall line when `stats`), then ends the
// process with `code` without running destructors or atexit handlers (std::_Exit).
[[noreturn]] void exitWithoutTeardown(int code, bool stats);
