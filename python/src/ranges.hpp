// Samples [0, n) in contiguous ranges over worker threads, for the batch calls of robot.cpp
// (the numeric path) and batch.cpp (the generated code).
#pragma once

#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

namespace casadyn::python {

// Runs work(t, begin, end) for `workers` ranges of about n / workers samples each, range 0 in
// the calling thread; no exception leaves a thread. Returns the exception of the lowest range
// that failed (so the first failing sample, as in one thread), or null.
template <class Work>
std::exception_ptr run_ranges(long n, long workers, Work&& work) {
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(workers));
  auto guarded = [&](long t, long begin, long end) {
    try {
      work(t, begin, end);
    } catch (...) {
      errors[std::size_t(t)] = std::current_exception();
    }
  };
  const long chunk = (n + workers - 1) / workers;
  std::vector<std::thread> pool;
  for (long t = 1; t < workers; ++t)
    pool.emplace_back(guarded, t, std::min(n, t * chunk), std::min(n, (t + 1) * chunk));
  guarded(0, 0, std::min(n, chunk));
  for (std::thread& thread : pool) thread.join();
  for (const std::exception_ptr& e : errors)
    if (e) return e;
  return nullptr;
}

}  // namespace casadyn::python
