#include "commands.hpp"

namespace trispace::cli {

void registerInspect(CLI::App& app) {
  auto* cmd = app.add_subcommand("inspect", "Print a model's terms at a state");
  cmd->callback([] {});
}

}  // namespace trispace::cli
