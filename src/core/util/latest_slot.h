#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <utility>

namespace lookout {

// A hand-over slot of capacity one between two threads (GUIDE §3). Put() replaces a value the
// consumer has not taken yet and counts it as dropped, so a slow consumer always gets the
// newest frame (live input, paced playback). PutWhenEmpty() waits instead, so nothing is
// dropped (offline processing). Close() wakes every waiter; afterwards puts fail and takes
// return nullopt.
template <typename T>
class LatestSlot {
 public:
  // False when closed. Replacing an untaken value counts one drop.
  bool Put(T value) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (closed_) return false;
      if (value_) ++dropped_;
      value_ = std::move(value);
    }
    changed_.notify_all();
    return true;
  }

  // Waits until the consumer has taken the previous value; false when closed meanwhile.
  bool PutWhenEmpty(T value) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return closed_ || !value_; });
    if (closed_) return false;
    value_ = std::move(value);
    lock.unlock();
    changed_.notify_all();
    return true;
  }

  // Waits up to `timeout` for a value; nullopt on a timeout, after Interrupt() or when closed.
  std::optional<T> TakeFor(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, timeout, [this] { return closed_ || interrupted_ || value_; });
    interrupted_ = false;
    std::optional<T> taken;
    if (closed_ || !value_) return taken;
    taken.swap(value_);
    lock.unlock();
    changed_.notify_all();  // a PutWhenEmpty() may be waiting
    return taken;
  }

  // Makes a waiting (or the next) TakeFor() return early, so the consumer can do other work
  // (commands posted to it) without polling.
  void Interrupt() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      interrupted_ = true;
    }
    changed_.notify_all();
  }

  void Close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
      value_.reset();
    }
    changed_.notify_all();
  }

  bool closed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return closed_;
  }

  int64_t dropped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<T> value_;
  int64_t dropped_ = 0;
  bool closed_ = false;
  bool interrupted_ = false;
};

}  // namespace lookout
