#pragma once
// Small helpers shared by the subcommands.
#include <Eigen/Core>
#include <string>

#include "trispace/model/model.hpp"

namespace trispace::cli {

// "0.1,0.2,-0.3" -> vector; the option name goes into the error message.
Eigen::VectorXd parseVectorOption(const std::string& text, const std::string& option, int expectedSize);

}  // namespace trispace::cli
