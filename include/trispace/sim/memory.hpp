#pragma once
// Memory a run needs, checked before it starts: a run that keeps its log holds every step in
// memory (RunLog), so a long run at a high rate can need more than the machine has. It is refused
// up front with a message saying how much it needs and how much there is, instead of being killed
// by the kernel hours into a learning job.

#include <cstddef>
#include <string>

#include "trispace/sim/simulation.hpp"

namespace trispace {

// Bytes of the RunLog of one full run of this simulation (what run(..., keepLog = true) allocates).
std::size_t runLogBytes(const Simulation& simulation);

// Memory the machine can give now without swapping: TRISPACE_MEMORY_LIMIT_MB when set, else
// MemAvailable of /proc/meminfo, else the physical memory; 0 when unknown.
std::size_t availableMemoryBytes();

// Throws ConfigError when `bytes` exceeds availableMemoryBytes(); `what` names the job in the message
// ("learn bmarm_star: the before and after logs").
void requireMemory(std::size_t bytes, const std::string& what);

}  // namespace trispace
