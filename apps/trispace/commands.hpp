#pragma once
// Each subcommand lives in its own file and registers itself on the top-level CLI11 app.
#include <CLI/CLI.hpp>

namespace trispace::cli {

void registerInspect(CLI::App& app);
void registerExportMjcf(CLI::App& app);
void registerConvert(CLI::App& app);

}  // namespace trispace::cli
