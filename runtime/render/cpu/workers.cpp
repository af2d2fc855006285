// workers.cpp - see workers.h.
#include "workers.h"

namespace p3d::cpu {

Workers::Workers() {
  if (std::thread::hardware_concurrency() >= 2) helper_ = std::thread([this] { loop(); });
}

Workers::~Workers() {
  if (!helper_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_one();
  helper_.join();
}

void Workers::run(std::function<void()> job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = std::move(job);
  }
  wake_.notify_one();
}

void Workers::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return !job_; });
}

void Workers::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return quit_ || job_; });
    if (quit_) return;
    lock.unlock();
    job_();
    lock.lock();
    job_ = nullptr;
    done_.notify_one();
  }
}

void Workers::forRanges(size_t n, size_t minSplit, const std::function<void(size_t, size_t)>& body) {
  if (!helper_.joinable() || n < minSplit) return body(0, n);
  const size_t half = n / 2;
  run([&] { body(half, n); });
  body(0, half);
  wait();
}

void Workers::forEach(size_t n, const std::function<void(size_t, int)>& job) {
  if (!helper_.joinable() || n < 2) {
    for (size_t i = 0; i < n; i++) job(i, 0);
    return;
  }
  std::atomic<size_t> next{0};
  auto take = [&](int thread) {
    for (size_t i; (i = next.fetch_add(1)) < n;) job(i, thread);
  };
  run([&] { take(1); });
  take(0);
  wait();
}

}  // namespace p3d::cpu
