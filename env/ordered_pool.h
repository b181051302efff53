// run_in_order: the episode tools' worker pool. Runs work(state, j) for j in [0, n) on `jobs`
// threads, each with its own state from make_state() (built on that thread: a simulator scene
// is never shared), and hands each result to emit(j, result) in index order as soon as it and
// every result before it are done, so the output of N jobs is the output of one. emit runs
// under the pool's lock. The first exception stops the pool (no new items start) and is
// rethrown after every thread has joined.
#pragma once
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace davil {

template <class MakeState, class Work, class Emit>
void run_in_order(size_t n, int jobs, MakeState make_state, Work work, Emit emit) {
  using State = decltype(make_state());
  using Result = decltype(work(std::declval<State&>(), size_t(0)));
  std::vector<std::optional<Result>> done(n);
  std::atomic<size_t> next{0};
  std::mutex mu;
  size_t emitted = 0;
  std::exception_ptr error;
  auto worker = [&] {
    try {
      State state = make_state();
      for (size_t j = next++; j < n; j = next++) {
        Result r = work(state, j);
        std::lock_guard<std::mutex> lock(mu);
        done[j] = std::move(r);
        for (; emitted < n && done[emitted]; ++emitted) {
          emit(emitted, *done[emitted]);
          done[emitted].reset();  // emitted: free it
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!error) error = std::current_exception();
      next = n;
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::max(1, jobs); ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace davil
