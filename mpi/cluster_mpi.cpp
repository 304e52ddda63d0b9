// The cluster over MPI. MPI is initialised only when a launcher (mpirun, srun) started us, so a
// plain `trispace ...` never pays for, or depends on, an MPI runtime.
#include <mpi.h>

#include <cstdlib>

#include "cluster.hpp"

namespace trispace::cluster {

namespace {
bool active = false;
int myRank = 0, mySize = 1;

bool launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

// Byte counts and displacements of every rank's part.
std::vector<std::string> split(const std::string& all, const std::vector<int>& counts) {
  std::vector<std::string> out;
  size_t at = 0;
  for (int c : counts) {
    out.push_back(all.substr(at, static_cast<size_t>(c)));
    at += static_cast<size_t>(c);
  }
  return out;
}

std::vector<int> displacements(const std::vector<int>& counts, size_t& total) {
  std::vector<int> d(counts.size());
  total = 0;
  for (size_t i = 0; i < counts.size(); ++i) {
    d[i] = static_cast<int>(total);
    total += static_cast<size_t>(counts[i]);
  }
  return d;
}
}  // namespace

void init(int& argc, char**& argv) {
  if (!launched()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  active = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &myRank);
  MPI_Comm_size(MPI_COMM_WORLD, &mySize);
}

void finalize() {
  if (active) MPI_Finalize();
  active = false;
}

void abort(int code) {
  if (active && mySize > 1) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

int rank() { return myRank; }
int size() { return mySize; }
std::string describe() { return mySize == 1 ? "1 process" : std::to_string(mySize) + " MPI ranks"; }

std::vector<std::string> allGather(const std::string& mine) {
  if (mySize == 1) return {mine};
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<size_t>(mySize));
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  size_t total = 0;
  const std::vector<int> disp = displacements(counts, total);
  std::string all(total, '\0');
  MPI_Allgatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), disp.data(), MPI_BYTE, MPI_COMM_WORLD);
  return split(all, counts);
}

std::vector<std::string> gather(const std::string& mine) {
  if (mySize == 1) return {mine};
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<size_t>(mySize));
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  size_t total = 0;
  const std::vector<int> disp = displacements(counts, total);
  std::string all(myRank == 0 ? total : 0, '\0');
  MPI_Gatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), disp.data(), MPI_BYTE, 0, MPI_COMM_WORLD);
  return myRank == 0 ? split(all, counts) : std::vector<std::string>{};
}

}  // namespace trispace::cluster
