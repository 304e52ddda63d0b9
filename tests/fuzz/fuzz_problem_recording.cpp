// libFuzzer harness: the problem recording reader (sim/problem_recording.hpp). What it accepts
// must hang together: every problem belongs to a step that points back at it, with blocks of the
// recorded sizes.
#include <sstream>

#include "fuzz_support.hpp"
#include "trispace/sim/problem_recording.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size), std::ios::binary);
  trispace::fuzz::onlyTrispaceErrors([&] {
    const trispace::ProblemRecording rec = trispace::readProblemRecording(in, "fuzz.tsqp");
    for (size_t i = 0; i < rec.problems.size(); ++i) {
      const trispace::RecordedProblem& p = rec.problems[i];
      if (p.step < 0 || static_cast<size_t>(p.step) >= rec.steps.size() ||
          rec.steps[static_cast<size_t>(p.step)].problem != static_cast<int>(i))
        __builtin_trap();
      if (p.H->rows() != rec.nv || p.H->cols() != rec.nv || p.Aeq->rows() != rec.neq || p.Ain->rows() != p.nin ||
          p.bin->size() != p.nin || p.nin > rec.ninCapacity)
        __builtin_trap();
    }
  });
  return 0;
}
