#pragma once
// summary.json of an online run (`trispace run`): simulate's keys plus robot, loop, feedback,
// safe_stop and memory (docs/online.md).

#include <string>

#include "trispace/experiment/experiment.hpp"
#include "trispace/io/json.hpp"
#include "trispace/online/online_runner.hpp"

namespace trispace {

nlohmann::json onlineRunSummary(const Experiment& experiment, const VecX& theta, const OnlineResult& result,
                                const std::string& robot);

}  // namespace trispace
