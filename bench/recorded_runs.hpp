#pragma once
// The recorded runs that bench_qp and bench_controller replay (docs/performance.md, "Recorded
// sequences"): one real noisy run of each experiment with its own seed and sensor noise, recorded
// at start (sim/problem_recording.hpp), or read from $TRISPACE_RECORDINGS/<name>.tsqp when that
// file exists (written by `trispace simulate EXPERIMENT --record-problems FILE` with the same
// duration). Add a robot by adding a row.

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "trispace/io/experiment_io.hpp"
#include "trispace/sim/problem_recording.hpp"

namespace trispace::bench {

struct RecordedRun {
  const char* name;        // the benchmark's <run>
  const char* experiment;  // experiments/<experiment>.yaml
  // Seconds of the run recorded from its start (0: the whole trajectory). The 8S neck's problems
  // are ~20 KB each (nv = 100, neq = 24): its first 2 s (2000 QPs, ~40 MB) keep the replay in
  // memory and the slow peers' passes under a minute.
  double duration;
};

inline constexpr RecordedRun kRecordedRuns[] = {
    {"BMArm_star_row3", "bmarm_star_row3", 0.0},
    {"SpiderArm_rose", "spiderarm_rose", 0.0},
    {"Neck_head", "neck_head", 2.0},
    {"FASTKIT_star", "fastkit_star", 0.0},
    // The generated chains (docs/performance.md, "Scaling"); the long ones cut to keep ~40 MB.
    {"chain_n4", "scaling/chain_n4", 0.0},
    {"chain_n8", "scaling/chain_n8", 0.0},
    {"chain_n12", "scaling/chain_n12", 0.0},
    {"chain_n24", "scaling/chain_n24", 2.0},
    {"chain_n48", "scaling/chain_n48", 0.5},
};

inline Experiment loadRecordedExperiment(const RecordedRun& run) {
  Experiment ex = loadExperiment(std::string(TRISPACE_SOURCE_DIR) + "/experiments/" + run.experiment + ".yaml");
  if (run.duration > 0.0) ex.run.duration = run.duration;
  return ex;
}

inline ProblemRecording loadRecording(const RecordedRun& run, const Experiment& ex) {
  if (const char* dir = std::getenv("TRISPACE_RECORDINGS")) {
    const std::string path = std::string(dir) + "/" + run.name + ".tsqp";
    if (std::filesystem::exists(path)) {
      std::fprintf(stderr, "%s: reading %s\n", run.name, path.c_str());
      return readProblemRecording(path);
    }
  }
  std::fprintf(stderr, "%s: recording a run of experiments/%s.yaml (seed %llu)\n", run.name, run.experiment,
               static_cast<unsigned long long>(ex.seed));
  Simulation sim = ex.makeSimulation();
  return recordRun(sim, ex.theta0, ex.seed, ex.name);
}

// Whether --benchmark_filter (read from argv before benchmark::Initialize) selects any of these
// names, so that only the runs asked for are simulated and recorded.
inline bool selected(int argc, char** argv, const std::vector<std::string>& names) {
  std::string filter;
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--benchmark_filter=", 19) == 0) filter = argv[i] + 19;
  if (filter.empty() || filter == "all" || filter == ".") return true;
  const bool negate = filter[0] == '-';
  const std::regex re(negate ? filter.substr(1) : filter);
  // Google Benchmark's names go on with "/iterations:..." after ours.
  for (const std::string& n : names)
    if (std::regex_search(n, re) != negate || std::regex_search(n + "/", re) != negate) return true;
  return false;
}

}  // namespace trispace::bench
