// Deterministic parallel loops for the renderer (namespace gestalt::internal), on std::thread
// (gestalt_render links no threading library). The range [0, count) is cut into chunks of
// `chunk` indices, which the threads take in any order; callers write each chunk's results
// to its own place (or per index), so the result does not depend on the number of threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace gestalt::internal {

// Threads to use for `count` items in chunks of `chunk`: `requested` (0: one per hardware
// thread), at most one per chunk, at least 1.
inline unsigned ThreadsFor(std::size_t count, std::size_t chunk, int requested) {
  const std::size_t chunks = (count + chunk - 1) / chunk;
  unsigned threads = requested > 0 ? static_cast<unsigned>(requested) : std::thread::hardware_concurrency();
  return static_cast<unsigned>(std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(chunks, 1)));
}

// Calls body(worker, chunkIndex, begin, end) for every chunk of [0, count), on `threads`
// threads (worker in [0, threads): the caller's own thread is worker 0, so per-thread scratch
// can be indexed by it). Serial, in order, when threads == 1.
template <typename Body>
void ParallelChunks(std::size_t count, std::size_t chunk, unsigned threads, Body&& body) {
  const std::size_t chunks = (count + chunk - 1) / chunk;
  auto run = [&](unsigned worker, std::atomic<std::size_t>* next) {
    for (std::size_t c = next ? (*next)++ : 0; c < chunks; c = next ? (*next)++ : c + 1)
      body(worker, c, c * chunk, std::min(count, (c + 1) * chunk));
  };
  if (threads <= 1 || chunks <= 1) {
    run(0, nullptr);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(run, t, &next);
  run(0, &next);
  for (std::thread& t : pool) t.join();
}

}  // namespace gestalt::internal
