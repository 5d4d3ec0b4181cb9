#pragma once
// The sweep's live progress line on stderr (done/total, rate, ETA), redrawn by a thread of its
// own every 200 ms; only when asked (stderr is a terminal).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <thread>

namespace pdr::experiments {

/// Live progress on stderr: done/total, rate, ETA; only when asked (stderr is a terminal).
class Progress {
 public:
  Progress(bool on, std::size_t total) : on_(on), total_(total), start_(clock::now()) {
    if (on_) thread_ = std::thread([this] { loop(); });
  }
  ~Progress() {
    if (!on_) return;
    {
      std::lock_guard lock(m_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
    print();
    std::fputc('\n', stderr);
  }
  void add(std::size_t n) { done_.fetch_add(n, std::memory_order_relaxed); }

 private:
  using clock = std::chrono::steady_clock;
  void loop() {
    std::unique_lock lock(m_);
    while (!cv_.wait_for(lock, std::chrono::milliseconds(200), [this] { return stop_; })) print();
  }
  void print() const {
    const auto done = done_.load(std::memory_order_relaxed);
    const double s = std::chrono::duration<double>(clock::now() - start_).count();
    const double rate = s > 0.0 ? static_cast<double>(done) / s : 0.0;
    const double eta = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
    std::fprintf(stderr, "\r%zu/%zu walk runs, %.0f/s, ETA %.1f s   ", done, total_, rate, eta);
    std::fflush(stderr);
  }
  bool on_;
  std::size_t total_;
  clock::time_point start_;
  std::atomic<std::size_t> done_{0};
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace pdr::experiments
