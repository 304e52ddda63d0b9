#include "trispace/experiment/experiment.hpp"

namespace trispace {

LearningResult learnTheta(const Experiment& experiment, int jobs, const LearningCallback& progress,
                          EvaluationSharing* sharing) {
  return learnTheta(experiment, experiment.learning, jobs, progress, sharing);
}

}  // namespace trispace
