// A tiny fork-join pool for running the components of one executor level in parallel.
// The calling thread works too; workers sleep between levels.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace agarre {

class ThreadPool {
 public:
  explicit ThreadPool(unsigned workers) {
    for (unsigned i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
  }
  ~ThreadPool() {
    {
      std::lock_guard<std::mutex> lock(m_);
      quit_ = true;
    }
    cv_.notify_all();
    for (auto& t : threads_) t.join();
  }
  // Calls fn(k) for k in [0, count), returns when all calls are done.
  void parallel_for(std::size_t count, const std::function<void(std::size_t)>& fn) {
    {
      std::lock_guard<std::mutex> lock(m_);
      fn_ = &fn;
      count_ = count;
      next_.store(0);
      done_ = 0;
      ++generation_;
    }
    cv_.notify_all();
    run_items();
    std::unique_lock<std::mutex> lock(m_);
    done_cv_.wait(lock, [&] { return done_ == count_; });
    fn_ = nullptr;
  }

 private:
  void run_items() {
    std::size_t finished = 0;
    for (std::size_t k; (k = next_.fetch_add(1)) < count_;) {
      (*fn_)(k);
      ++finished;
    }
    if (finished) {
      std::lock_guard<std::mutex> lock(m_);
      done_ += finished;
      if (done_ == count_) done_cv_.notify_all();
    }
  }
  void work() {
    std::uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(m_);
        cv_.wait(lock, [&] { return quit_ || generation_ != seen; });
        if (quit_) return;
        seen = generation_;
      }
      run_items();
    }
  }

  std::vector<std::thread> threads_;
  std::mutex m_;
  std::condition_variable cv_, done_cv_;
  const std::function<void(std::size_t)>* fn_ = nullptr;
  std::size_t count_ = 0;
  std::atomic<std::size_t> next_{0};
  std::size_t done_ = 0;
  std::uint64_t generation_ = 0;
  bool quit_ = false;
};

}  // namespace agarre
