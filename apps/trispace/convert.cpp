// trispace convert caspr [DIR] [--bodies B --cables C [--opspace O]] [--cable-set NAME]
//                        [--opspace-set NAME] [--effort-bound X] [--name NAME] [-o MODEL.yaml]:
// a CASPR XML model as a trispace YAML model (docs/caspr.md).
// trispace convert urdf ROBOT.urdf [--cables CABLES.yaml] [-o MODEL.yaml]: a URDF robot and its
// cable sidecar as a trispace YAML model (docs/urdf.md).
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "trispace/io/caspr.hpp"
#include "trispace/io/model_io.hpp"
#include "trispace/io/urdf.hpp"

namespace trispace::cli {

namespace {

struct ConvertCasprOptions {
  std::string directory, bodies, cables, opspace, output;
  CasprOptions caspr;
};

// Where the YAML came from and what CASPR left for us to choose, so the reader can review it.
std::string provenance(const CasprModelFiles& files, const CasprOptions& options, const Model& model) {
  std::ostringstream s;
  s << "# Converted by 'trispace convert caspr' from:\n#   " << files.bodies << "\n#   " << files.cables
    << " (cable set: " << (options.cableSet.empty() ? "the file's default" : options.cableSet) << ")\n";
  if (!files.opspace.empty())
    s << "#   " << files.opspace << " (operational set: "
      << (options.opSet.empty() ? "the file's default" : options.opSet) << ")\n";
  if (model.p > 0)
    s << "# CASPR gives no joint-effort bounds: every actuated joint got +-" << options.defaultEffortBound
      << " (--effort-bound); review them.\n";
  return s.str();
}

// The YAML to standard output, or to the file.
void emit(const std::string& output, const std::string& text) {
  if (output.empty()) {
    std::cout << text;
    return;
  }
  std::ofstream out(output);
  if (!(out << text)) throw ConfigError(SourceLocation{output, 0, 0, ""}, "cannot write file");
}

struct ConvertUrdfOptions {
  std::string urdf, cables, output;
};

void registerConvertUrdf(CLI::App& convert) {
  auto opts = std::make_shared<ConvertUrdfOptions>();
  auto* cmd = convert.add_subcommand("urdf", "A URDF robot with its cable sidecar (YAML) -> YAML");
  cmd->add_option("urdf", opts->urdf, "URDF file")->required();
  cmd->add_option("--cables", opts->cables,
                  "The sidecar: cables, active joints, initial state (docs/urdf.md; default: the URDF's path with .cables.yaml)");
  cmd->add_option("-o,--output", opts->output, "Output YAML file (default: standard output)");
  cmd->callback([opts] {
    const std::string cables = opts->cables.empty() ? urdfSidecarPath(opts->urdf) : opts->cables;
    const Model model = loadUrdfModel(opts->urdf, cables);
    emit(opts->output, "# Converted by 'trispace convert urdf' from:\n#   " + opts->urdf + "\n#   " + cables + "\n" +
                           modelToYaml(model));
  });
}

}  // namespace

void registerConvert(CLI::App& app) {
  auto* convert = app.add_subcommand("convert", "Convert a model from another format into a trispace YAML model");
  convert->require_subcommand(1);
  auto opts = std::make_shared<ConvertCasprOptions>();
  auto* cmd = convert->add_subcommand("caspr", "A CASPR XML model (bodies, cables, operational spaces) -> YAML");
  cmd->add_option("directory", opts->directory,
                  "CASPR model directory (<name>_bodies.xml, <name>_cables.xml, <name>_operational_spaces.xml)");
  cmd->add_option("--bodies", opts->bodies, "CASPR bodies file");
  cmd->add_option("--cables", opts->cables, "CASPR cables file");
  cmd->add_option("--opspace", opts->opspace, "CASPR operational spaces file (optional)");
  cmd->add_option("--cable-set", opts->caspr.cableSet, "Cable set id (default: the file's default_cable_set)");
  cmd->add_option("--opspace-set", opts->caspr.opSet,
                  "Operational set id (default: the file's default_operational_set)");
  cmd->add_option("--effort-bound", opts->caspr.defaultEffortBound,
                  "Symmetric effort bound given to every actuated joint, N or N m (CASPR has none)")
      ->capture_default_str();
  cmd->add_option("--name", opts->caspr.name, "Model name (default: from the bodies file name)");
  cmd->add_option("-o,--output", opts->output, "Output YAML file (default: standard output)");
  cmd->callback([opts] {
    CasprModelFiles files;
    if (!opts->directory.empty()) {
      if (!opts->bodies.empty() || !opts->cables.empty() || !opts->opspace.empty())
        throw ConfigError("convert caspr: give either a model directory or --bodies/--cables/--opspace, not both");
      files = findCasprModelFiles(opts->directory);
    } else {
      if (opts->bodies.empty() || opts->cables.empty())
        throw ConfigError("convert caspr: give a model directory, or both --bodies and --cables");
      files = {opts->bodies, opts->cables, opts->opspace};
    }
    const Model model = loadCasprModel(files.bodies, files.cables, files.opspace, opts->caspr);
    emit(opts->output, provenance(files, opts->caspr, model) + modelToYaml(model));
  });
  registerConvertUrdf(*convert);
}

}  // namespace trispace::cli
