// Runs the components of one cycle on a few threads, each as soon as the components it reads
// from (without delay) have stepped. Unlike running the executor's levels one after the other,
// nothing waits at a level boundary: the left and right image chains of a stereo task overlap
// completely even when their components take different times.
// The calling thread works too; workers sleep between cycles.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "realtime.hpp"

namespace agarre {

class DagRunner {
 public:
  // successors[i]: the nodes that read node i's outputs without delay (each listed once).
  // `order` is a topological order; among ready nodes, those earlier in it start first.
  // realtime_priority > 0: the workers run under SCHED_FIFO at it (the executor says whether
  // the system allowed it, for its own thread).
  DagRunner(std::vector<std::vector<std::size_t>> successors, const std::vector<std::size_t>& order, unsigned workers,
            int realtime_priority = 0)
      : successors_(std::move(successors)), predecessors_(successors_.size(), 0), rank_(successors_.size(), 0) {
    for (const auto& next : successors_)
      for (std::size_t s : next) ++predecessors_[s];
    for (std::size_t k = 0; k < order.size(); ++k) rank_[order[k]] = k;
    remaining_.resize(successors_.size());
    ready_.reserve(successors_.size());
    for (unsigned i = 0; i < workers; ++i)
      threads_.emplace_back([this, realtime_priority] {
        if (realtime_priority > 0) (void)use_realtime_priority(realtime_priority);
        work();
      });
  }
  DagRunner(const DagRunner&) = delete;
  DagRunner& operator=(const DagRunner&) = delete;
  ~DagRunner() {
    {
      std::lock_guard<std::mutex> lock(m_);
      quit_ = true;
    }
    cv_.notify_all();
    for (auto& t : threads_) t.join();
  }

  // Calls step(i) once for every node, each after all its predecessors; returns when all are
  // done. step must not throw (the executor catches component exceptions itself).
  void run(const std::function<void(std::size_t)>& step) {
    std::unique_lock<std::mutex> lock(m_);
    step_ = &step;
    finished_ = 0;
    remaining_ = predecessors_;
    ready_.clear();
    for (std::size_t i = 0; i < successors_.size(); ++i)
      if (predecessors_[i] == 0) push_ready(i);
    cv_.notify_all();
    while (finished_ < successors_.size()) {
      if (ready_.empty()) {
        done_cv_.wait(lock, [&] { return !ready_.empty() || finished_ == successors_.size(); });
        continue;
      }
      run_one(lock);
    }
    step_ = nullptr;
  }

 private:
  // Keeps ready_ sorted by descending rank, so that back() is the earliest in topological order.
  void push_ready(std::size_t i) {
    auto at = ready_.begin();
    while (at != ready_.end() && rank_[*at] > rank_[i]) ++at;
    ready_.insert(at, i);
  }
  // Pops a ready node, steps it unlocked, then releases its successors. Called locked.
  void run_one(std::unique_lock<std::mutex>& lock) {
    const std::size_t i = ready_.back();
    ready_.pop_back();
    const auto* step = step_;
    lock.unlock();
    (*step)(i);
    lock.lock();
    ++finished_;
    bool released = false;
    for (std::size_t s : successors_[i]) {
      if (--remaining_[s] == 0) {
        push_ready(s);
        released = true;
      }
    }
    if (released) cv_.notify_all();
    if (released || finished_ == successors_.size()) done_cv_.notify_all();
  }
  void work() {
    std::unique_lock<std::mutex> lock(m_);
    for (;;) {
      cv_.wait(lock, [&] { return quit_ || !ready_.empty(); });
      if (quit_) return;
      run_one(lock);
    }
  }

  const std::vector<std::vector<std::size_t>> successors_;
  std::vector<std::size_t> predecessors_;  // undelayed inputs' distinct sources, per node
  std::vector<std::size_t> rank_;          // position in the topological order
  std::vector<std::thread> threads_;
  std::mutex m_;
  std::condition_variable cv_;       // workers: a node is ready, or quit
  std::condition_variable done_cv_;  // caller: a node is ready, or all are done
  const std::function<void(std::size_t)>* step_ = nullptr;
  std::vector<std::size_t> remaining_;  // predecessors still to step, this cycle
  std::vector<std::size_t> ready_;
  std::size_t finished_ = 0;
  bool quit_ = false;
};

}  // namespace agarre
