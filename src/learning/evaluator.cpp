// Evaluations of theta by whole runs, on a pool of threads (and MPI ranks, given a sharing).
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <new>
#include <thread>

#include "internal.hpp"
#include "trispace/base/errors.hpp"

namespace trispace {

Evaluator::Evaluator(const RunSetup& setup, const LearningSettings& settings, int jobs, EvaluationSharing* sharing)
    : seed_(setup.seed), noise_(settings.noise), sharing_(sharing) {
  jobs = std::max(1, jobs);
  for (int j = 0; j < jobs; ++j) sims_.push_back(std::make_unique<Simulation>(setup));
}

Evaluator::~Evaluator() = default;

std::uint64_t Evaluator::noiseSeed(int evaluation, int iteration) const {
  switch (noise_) {
    case LearningSettings::Noise::Common: return seed_;
    case LearningSettings::Noise::PerIteration:
      return detail::splitmix(seed_ * 0x100000001B3ull + static_cast<std::uint64_t>(iteration));
    case LearningSettings::Noise::PerEvaluation: break;
  }
  return detail::splitmix(seed_ * 0x100000001B3ull + (1ull << 40) + static_cast<std::uint64_t>(evaluation));
}

void runInParallel(size_t count, size_t workers, const std::function<void(size_t, size_t)>& work,
                   const std::function<std::string(size_t)>& describe) {
  std::atomic<size_t> next{0};
  std::mutex failureMutex;
  std::exception_ptr failure;
  size_t failed = 0;
  auto worker = [&](size_t w) {
    for (size_t k = next.fetch_add(1); k < count; k = next.fetch_add(1)) {
      try {
        work(k, w);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure) {
          failure = std::current_exception();
          failed = k;
        }
        next = count;
      }
    }
  };
  workers = std::min(workers, count);
  if (workers <= 1) {
    worker(0);
  } else {
    std::vector<std::thread> pool;
    for (size_t w = 0; w < workers; ++w) pool.emplace_back(worker, w);
    for (auto& th : pool) th.join();
  }
  if (!failure) return;
  const std::string where = describe(failed) + " failed: ";
  try {
    std::rethrow_exception(failure);
  } catch (const std::bad_alloc&) {
    throw Error(where + "out of memory");
  } catch (const std::exception& e) {
    throw Error(where + e.what());
  } catch (...) {
    throw Error(where + "an exception that is not a std::exception");
  }
}

std::vector<Evaluation> Evaluator::evaluate(const std::vector<VecX>& thetas, int iteration) {
  std::vector<Evaluation> out(thetas.size());
  const int first = done_;
  std::vector<size_t> here;
  for (size_t k = 0; k < thetas.size(); ++k)
    if (!sharing_ || sharing_->evaluatesHere(static_cast<int>(k), static_cast<int>(thetas.size()))) here.push_back(k);
  // A run does not throw, but running out of memory (or a bug) still can.
  runInParallel(
      here.size(), sims_.size(),
      [&](size_t h, size_t w) {
        const size_t k = here[h];
        Evaluation& e = out[k];
        e.index = first + static_cast<int>(k);
        e.iteration = iteration;
        e.theta = thetas[k];
        const RunResult r = sims_[w]->run(thetas[k], noiseSeed(e.index, iteration), false);
        e.success = r.success;
        e.failureReason = r.failureReason;
        e.metrics = r.metrics;
        e.plannedSteps = sims_[w]->steps();
        e.PE = r.metrics.PE;
        e.PC = r.metrics.PC;
        e.PD = r.metrics.PD;
        e.wallTimeS = r.wallTimeS;
      },
      [&](size_t h) {
        return "learning: evaluation " + std::to_string(first + static_cast<int>(here[h])) + " (iteration " +
               std::to_string(iteration) + ")";
      });
  if (sharing_) sharing_->share(out);
  done_ += static_cast<int>(thetas.size());
  return out;
}

LearningResult learnTheta(const RunSetup& setup, const LearningSettings& settings, int jobs,
                          const LearningCallback& progress, EvaluationSharing* sharing) {
  Evaluator evaluator(setup, settings, jobs, sharing);
  VecX lower, upper;
  learningBounds(settings, setup.theta0, lower, upper);
  const BatchFunction batch = [&](const std::vector<VecX>& thetas, int iteration) {
    return evaluator.evaluate(thetas, iteration);
  };
  return optimiseTheta(settings, setup.theta0, lower, upper, setup.model->p > 0, setup.seed, batch, progress);
}

}  // namespace trispace
