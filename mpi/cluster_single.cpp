// The cluster of a build without MPI: one process. Started as several (mpirun, srun), rank 0 says
// so and does all the work; the others leave at once, so nothing is computed or written twice.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cluster.hpp"

namespace trispace::cluster {

namespace {
int envInt(std::initializer_list<const char*> names, int fallback) {
  for (const char* n : names)
    if (const char* v = std::getenv(n)) return std::atoi(v);
  return fallback;
}
}  // namespace

void init(int&, char**&) {
  const int launchedSize = envInt({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_NTASKS"}, 1);
  const int launchedRank = envInt({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK", "SLURM_PROCID"}, 0);
  if (launchedSize <= 1) return;
  if (launchedRank != 0) std::exit(0);
  std::fprintf(stderr,
               "trispace: started as %d processes, but built without MPI: this one does all the work on one "
               "machine and the other %d exit (install libopenmpi-dev and rebuild to spread the work)\n",
               launchedSize, launchedSize - 1);
}

void finalize() {}
void abort(int code) { std::exit(code); }
int rank() { return 0; }
int size() { return 1; }
std::string describe() { return "1 process"; }
std::vector<std::string> allGather(const std::string& mine) { return {mine}; }
std::vector<std::string> gather(const std::string& mine) { return {mine}; }

}  // namespace trispace::cluster
