// trispace export-mjcf MODEL [-o FILE]: the model as MuJoCo MJCF, for viewing it in MuJoCo and
// checking our dynamics against it (docs/mjcf.md).
#include <iostream>

#include "cli_util.hpp"
#include "commands.hpp"
#include "trispace/io/mjcf.hpp"
#include "trispace/io/model_io.hpp"

namespace trispace::cli {

namespace {

struct ExportMjcfOptions {
  std::string model;
  ModelOptions modelOptions;
  std::string output;
  MjcfOptions mjcf;
  bool noGeoms = false;
};

}  // namespace

void registerExportMjcf(CLI::App& app) {
  auto opts = std::make_shared<ExportMjcfOptions>();
  auto* cmd = app.add_subcommand("export-mjcf", "Write a model as MuJoCo MJCF (bodies, hinge/slide joints, cables as tendons)");
  cmd->add_option("model", opts->model, "Model file (YAML) or CASPR model directory")->required();
  addModelOptions(cmd, opts->modelOptions);
  cmd->add_option("-o,--output", opts->output, "Write to this file instead of standard output");
  cmd->add_option("--integrator", opts->mjcf.integrator, "MuJoCo integrator: Euler, RK4 or implicit")
      ->capture_default_str();
  cmd->add_option("--timestep", opts->mjcf.timestep, "MuJoCo time step (s)")->capture_default_str();
  cmd->add_flag("--joint-limits", opts->mjcf.enforceJointLimits,
                "Let MuJoCo enforce q_min/q_max (default: ranges written but limited=\"false\")");
  cmd->add_flag("--no-geoms", opts->noGeoms, "Leave out the capsules drawn for viewing");
  cmd->callback([opts] {
    const Model model = loadModelWith(opts->model, opts->modelOptions);
    opts->mjcf.viewGeoms = !opts->noGeoms;
    if (opts->output.empty())
      std::cout << modelToMjcf(model, opts->mjcf);
    else
      saveModelMjcf(model, opts->output, opts->mjcf);
  });
}

}  // namespace trispace::cli
