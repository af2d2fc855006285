// workers.h - the CPU renderer's second thread: a parallel for over ranges or over jobs.
#pragma once
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>

namespace p3d::cpu {

class Workers {
 public:
  // A helper thread when the machine has two or more cores (else everything runs here).
  Workers();
  ~Workers();
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;
  int threads() const { return helper_.joinable() ? 2 : 1; }

  // body(begin, end) over [0, n): the second half on the helper when n >= minSplit.
  void forRanges(size_t n, size_t minSplit, const std::function<void(size_t, size_t)>& body);
  // job(i, thread) for every i in [0, n), each thread taking the next i (thread 0 is this one).
  void forEach(size_t n, const std::function<void(size_t, int)>& job);

 private:
  void run(std::function<void()> job);  // on the helper
  void wait();
  void loop();
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::function<void()> job_;
  bool quit_ = false;
  std::thread helper_;
};

}  // namespace p3d::cpu
