// The few loops over millions of items (the number lists of a big mesh, its faces) split over
// the machine's cores. A 2-core machine reads and flattens a 1M-triangle mesh in about 60% of
// the time it takes on one.
#pragma once
#include <algorithm>
#include <exception>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

// How many pieces a big loop is cut into: one per core, at most 8.
inline unsigned parallelPieces() {
  return std::clamp(std::thread::hardware_concurrency(), 1u, 8u);
}

// Piece i of `pieces` equal pieces of [0, n): [first, second).
inline std::pair<size_t, size_t> pieceRange(unsigned i, unsigned pieces, size_t n) {
  auto start = [&](unsigned k) { return n / pieces * k + std::min<size_t>(k, n % pieces); };
  return {start(i), start(i + 1)};
}

// Calls work(i) for every i in [0, count), each on its own thread (i = 0 on this one), and
// returns when all are done. A thread that cannot be started runs its piece here instead; an
// exception thrown by a piece is rethrown here, the first one in order.
template <class Work>
void runPieces(unsigned count, Work work) {
  std::vector<std::exception_ptr> failed(count);
  auto guarded = [&](unsigned i) {
    try {
      work(i);
    } catch (...) {
      failed[i] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (unsigned i = 1; i < count; ++i) {
    try {
      threads.emplace_back(guarded, i);
    } catch (const std::system_error&) {
      guarded(i);
    }
  }
  guarded(0);
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
}
