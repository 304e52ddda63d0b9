#pragma once
// Reading logs for `trispace identify` (docs/calibration.md, "Dynamic identification") and
// writing its report.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "trispace/calibration/identification.hpp"

namespace trispace {

// The samples of one or more log.csv files of `model`: the estimate (qest<i>) differentiated by
// the Savitzky-Golay filter of settings.window / settings.order (zero phase), the measured
// tensions (tm_<cable>) and the active efforts (tau<i>) smoothed by the same filter; rows within
// half a window of a file's ends are dropped; at most maxSamples (0: all) rows are kept, evenly
// spaced. Throws ConfigError naming the file (and line): a missing column (another robot's log,
// a run without load cells), a row of the wrong width, a value that is not a number, a NaN row,
// a time step that is not uniform, a file shorter than the window.
IdentificationSamples readIdentificationLogs(const std::vector<std::string>& paths, const Model& model,
                                             const IdentificationSettings& settings, int maxSamples);

// The report: every parameter (prior, estimate, change, sigma, identifiable), the base
// combinations (identified and held), the residuals per joint before and after.
nlohmann::json identificationJson(const Model& model, const IdentificationResult& result);

}  // namespace trispace
