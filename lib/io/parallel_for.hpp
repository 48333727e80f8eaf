#pragma once
// Runs independent items on a few threads. Each item writes only its own result slot or file,
// so outputs never depend on completion order; progress calls are serialised.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "io/progress.hpp"

namespace ccvfh::io {

inline void parallelFor(std::size_t n, int jobs, const std::function<void(std::size_t)>& work,
                        const ProgressCallback& progress) {
  unsigned threads = jobs > 0 ? static_cast<unsigned>(jobs) : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(n, 1)));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::exception_ptr error;
  std::size_t done = 0;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next++;
      if (i >= n || failed) return;
      try {
        work(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (progress) progress(done, n);
    }
  };
  // The calling thread is one of the workers: its allocations reuse what the caller freed, where
  // a new thread starts in an arena of fresh pages (page faults were a tenth of ccvfh-grasp's time
  // with two threads on a table_1 frame).
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace ccvfh::io
