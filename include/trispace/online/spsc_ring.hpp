#pragma once
// A fixed ring of preallocated values from one writer thread to one reader thread, wait-free
// on both sides: push() copies in (or drops and counts the value when the ring is full) and
// pop() copies the oldest out. Used where the reader must see every value, not just the newest
// (each feedback sample is checked by the watchdog).

#include <atomic>
#include <vector>

namespace trispace {

template <class T>
class SpscRing {
 public:
  SpscRing(const T& prototype, int capacity) : slots_(static_cast<size_t>(capacity < 2 ? 2 : capacity), prototype) {}

  // Writer: the slot to fill, then commit(); false when full (the value is dropped and counted).
  T* claim() {
    const long long head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) >= static_cast<long long>(slots_.size())) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return nullptr;
    }
    return &slots_[static_cast<size_t>(head % static_cast<long long>(slots_.size()))];
  }
  void commit() { head_.store(head_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

  // Reader: the oldest value not yet read, or null; release() when done with it.
  const T* peek() const {
    const long long tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return nullptr;
    return &slots_[static_cast<size_t>(tail % static_cast<long long>(slots_.size()))];
  }
  void release() { tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

  long long dropped() const { return dropped_.load(); }

 private:
  std::vector<T> slots_;
  std::atomic<long long> head_{0}, tail_{0}, dropped_{0};
};

}  // namespace trispace
