#include "app/process_exit.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/stats.h"

namespace {
std::chrono::steady_clock::time_point processStart = std::chrono::steady_clock::now();
}

void noteProcessStart() { processStart = std::chrono::steady_clock::now(); }

void exitWithoutTeardown(int code, bool stats) {
  if (stats)
    printWallTime(std::cerr, std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                           processStart).count());
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
}
