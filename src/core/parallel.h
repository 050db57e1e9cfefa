// Chunked parallel loops whose results do not depend on the number of threads (private to the
// library).
//
// for_chunks(chunks, workers, f) calls f(chunk, worker) once for every chunk in [0, chunks), on
// `workers` threads (from worker_count; worker 0 is the calling thread), so that state a thread
// may not share (a SizeField copy) can live in a per-worker slot. The caller fixes the chunks
// (a fixed number of items each, never "one per thread") and combines their results in chunk
// order, so a sum, a minimum or a buffer comes out bit for bit the same whatever the count.
// An exception thrown by f stops the loop; the one of the lowest chunk that threw is rethrown.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace frontmesh::detail {

// The threads to use for `requested` (0 = all cores) and `chunks` pieces of work.
inline std::size_t worker_count(int requested, std::size_t chunks) {
  std::size_t n = requested > 0 ? static_cast<std::size_t>(requested)
                                : std::max<std::size_t>(std::thread::hardware_concurrency(), 1);
  return std::max<std::size_t>(std::min(n, chunks), 1);
}

template <class F>
void for_chunks(std::size_t chunks, std::size_t workers, F&& f) {
  if (workers <= 1 || chunks <= 1) {
    for (std::size_t c = 0; c < chunks; ++c) f(c, std::size_t{0});
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::vector<std::exception_ptr> errors(chunks);
  auto work = [&](std::size_t worker) {
    for (std::size_t c = next++; c < chunks && !failed; c = next++) {
      try {
        f(c, worker);
      } catch (...) {
        errors[c] = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  for (std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

// The number of chunks of `size` items that cover n items.
inline std::size_t chunk_count(std::size_t n, std::size_t size) { return (n + size - 1) / size; }

}  // namespace frontmesh::detail
