#pragma once
// The pieces of a fixed-rate loop: the monotonic clock, sleeping to absolute deadlines (so one
// late period does not shift every later one), and asking the system for locked memory and a
// real-time scheduling class for the calling thread.

#include <string>

#include "trispace/online/robot.hpp"

namespace trispace {

// CLOCK_MONOTONIC in seconds.
Seconds monotonicNow() noexcept;
// Sleeps until the absolute monotonic time t (returns at once if it has passed).
void sleepUntil(Seconds t) noexcept;

struct RealtimeStatus {
  bool memoryLocked = false;        // mlockall(MCL_CURRENT | MCL_FUTURE) succeeded
  bool realtimeScheduling = false;  // SCHED_FIFO for the control thread
  std::string detail;               // why not, when not
};

// Locks memory and gives the calling thread SCHED_FIFO at `priority`, as far as the system allows.
RealtimeStatus enterRealtime(bool lockMemory, bool realtimeScheduling, int priority);
// Back to SCHED_OTHER for the calling thread, and unlocks memory if it was locked.
void leaveRealtime(const RealtimeStatus& status);

// Resident memory of this process in kB (/proc/self/statm), 0 when unknown.
long residentMemoryKb();

}  // namespace trispace
