#pragma once
// Small helpers shared by the subcommands.
#include <Eigen/Core>
#include <string>

#include <CLI/CLI.hpp>

#include "trispace/io/model_io.hpp"
#include "trispace/model/model.hpp"

namespace trispace::cli {

// How to read a model given on the command line (YAML file or CASPR directory).
struct ModelOptions {
  std::string format = "auto";
  CasprOptions caspr;
};
// --model-format, --cable-set, --opspace-set and --effort-bound on a subcommand.
void addModelOptions(CLI::App* cmd, ModelOptions& options);
Model loadModelWith(const std::string& path, const ModelOptions& options);

// "0.1,0.2,-0.3" -> vector; the option name goes into the error message.
Eigen::VectorXd parseVectorOption(const std::string& text, const std::string& option, int expectedSize);

}  // namespace trispace::cli
