#pragma once
// The processes one trispace command is spread over: the ranks of an MPI job, or just this one.
// The CLI is the only user; the library never includes this. Built with MPI (cluster_mpi.cpp)
// or without (cluster_single.cpp: one process, which says so when started by mpirun or srun).
// Everything here is collective: every rank calls it in the same order.

#include <memory>
#include <string>
#include <vector>

#include "trispace/learning/learning.hpp"

namespace trispace::cluster {

// Call first thing in main and last thing before returning.
void init(int& argc, char**& argv);
void finalize();
// Ends every rank after an error on one (collectives would otherwise wait for ever).
[[noreturn]] void abort(int code);

int rank();
int size();
inline bool root() { return rank() == 0; }
// "1 process" or "3 MPI ranks".
std::string describe();

// Every rank's bytes, in rank order, on every rank.
std::vector<std::string> allGather(const std::string& mine);
// Every rank's bytes, in rank order, on rank 0 (empty elsewhere).
std::vector<std::string> gather(const std::string& mine);

// Splits a learning batch over the ranks: evaluation k runs on rank k mod size.
std::unique_ptr<EvaluationSharing> makeEvaluationSharing();

}  // namespace trispace::cluster
