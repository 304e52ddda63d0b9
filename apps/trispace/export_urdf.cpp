// trispace export-urdf MODEL -o ROBOT.urdf [--sidecar CABLES.yaml]: the model as URDF, for
// robot_state_publisher and RViz, and the sidecar that holds what URDF cannot (docs/urdf.md).
#include <filesystem>
#include <fstream>

#include "cli_util.hpp"
#include "commands.hpp"
#include "trispace/io/model_io.hpp"
#include "trispace/io/urdf.hpp"

namespace trispace::cli {

namespace {

struct ExportUrdfOptions {
  std::string model;
  ModelOptions modelOptions;
  std::string output, sidecar;
};

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!(out << text)) throw ConfigError(SourceLocation{path, 0, 0, ""}, "cannot write file");
}

}  // namespace

void registerExportUrdf(CLI::App& app) {
  auto opts = std::make_shared<ExportUrdfOptions>();
  auto* cmd = app.add_subcommand("export-urdf", "Write a model as URDF (for RViz, robot_state_publisher) and its cable sidecar");
  cmd->add_option("model", opts->model, "Model file (YAML) or CASPR model directory")->required();
  addModelOptions(cmd, opts->modelOptions);
  cmd->add_option("-o,--output", opts->output, "The URDF file to write")->required();
  cmd->add_option("--sidecar", opts->sidecar, "The sidecar to write (default: the URDF's path with .cables.yaml)");
  cmd->callback([opts] {
    const Model model = loadModelWith(opts->model, opts->modelOptions);
    const std::string sidecar = opts->sidecar.empty() ? urdfSidecarPath(opts->output) : opts->sidecar;
    const UrdfFiles files = modelToUrdf(model, std::filesystem::path(sidecar).filename().string());
    write(opts->output, files.urdf);
    write(sidecar, files.sidecar);
  });
}

}  // namespace trispace::cli
