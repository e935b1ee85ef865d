// Finished cases on their way from the threads that evaluate them to the one
// thread that stores (or sends) them.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <vector>

#include "sweep/store/case_sink.h"

namespace sssp::sweep {

class OutcomeQueue {
 public:
  /// At most `capacity` outcomes wait: a worker that finds it full waits for
  /// the reader, so that a writer slower than the evaluation (a fast
  /// evaluator on many cores) bounds the memory instead of growing it.
  explicit OutcomeQueue(size_t capacity = 4096) : capacity_(capacity) {}

  void Push(CaseOutcome outcome) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      room_.wait(lock, [&] { return closed_ || queue_.size() < capacity_; });
      queue_.push_back(std::move(outcome));
    }
    ready_.notify_one();
  }
  void Close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    ready_.notify_one();
    room_.notify_all();
  }
  /// Outcomes the reader has written, handed back so that a worker's next
  /// case fills one of them and reuses its storage (its metrics, their names,
  /// its strings); `done` is left empty. At most `capacity` are kept.
  void Recycle(std::vector<CaseOutcome>* done) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (CaseOutcome& outcome : *done) {
        if (spare_.size() >= capacity_) break;
        spare_.push_back(std::move(outcome));
      }
    }
    done->clear();
  }
  /// A recycled outcome (its values stale, to be overwritten) or a new one.
  CaseOutcome TakeSpare() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (spare_.empty()) return CaseOutcome{};
    CaseOutcome outcome = std::move(spare_.back());
    spare_.pop_back();
    return outcome;
  }
  /// Waits up to `wait` for outcomes and moves them all into `out` (which it
  /// replaces); returns false once closed and drained.
  bool PopAll(std::deque<CaseOutcome>& out, std::chrono::steady_clock::duration wait) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait_for(lock, wait, [&] { return closed_ || !queue_.empty(); });
    out.clear();
    out.swap(queue_);
    const bool open = !(closed_ && out.empty());
    lock.unlock();
    room_.notify_all();
    return open;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_, room_;
  std::deque<CaseOutcome> queue_;
  std::vector<CaseOutcome> spare_;
  size_t capacity_;
  bool closed_ = false;
};

}  // namespace sssp::sweep
