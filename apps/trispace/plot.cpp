// trispace plot DIR [-o OUTDIR]: the figures of a run, learn or study directory, drawn by
// tools/plot.py (matplotlib) under Debian's /usr/bin/python3. The exit code is the script's.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "trispace/base/errors.hpp"

extern char** environ;

namespace trispace::cli {

namespace {

struct PlotOptions {
  std::string directory;
  std::string output;
};

// The interpreter that has matplotlib on Debian (the first python3 on PATH may not);
// TRISPACE_PYTHON overrides it.
std::string pythonPath() {
  const char* env = std::getenv("TRISPACE_PYTHON");
  return env && *env ? env : "/usr/bin/python3";
}

// TRISPACE_TOOLS if set, else the tools/ folder of the source tree this binary was built from.
std::string plotScript() {
  const char* env = std::getenv("TRISPACE_TOOLS");
  const std::filesystem::path tools = env && *env ? std::filesystem::path(env)
                                                  : std::filesystem::path(TRISPACE_SOURCE_DIR) / "tools";
  return (tools / "plot.py").string();
}

// Runs the program with these arguments (no shell, so any path is passed as it is) and returns
// its exit code, or 128 + signal if it was killed.
int runProgram(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  pid_t pid = 0;
  const int error = posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  if (error != 0) throw Error("plot: cannot run " + args[0] + ": " + std::strerror(error));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw Error("plot: lost track of " + args[0] + ": " + std::strerror(errno));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 1;
}

}  // namespace

int runPlotScript(const std::string& directory, const std::string& output) {
  const std::string python = pythonPath();
  if (access(python.c_str(), X_OK) != 0)
    throw Error("plot: " + python +
                " not found; plotting needs Debian's python3 with matplotlib: sudo apt-get install python3-matplotlib");
  const std::string script = plotScript();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(script, ec))
    throw Error("plot: " + script + " not found; set TRISPACE_TOOLS to the directory that holds plot.py");
  std::vector<std::string> args = {python, script};
  if (!output.empty()) args.insert(args.end(), {"-o", output});
  args.insert(args.end(), {"--", directory});  // a directory may begin with '-'
  return runProgram(args);
}

void registerPlot(CLI::App& app) {
  auto opts = std::make_shared<PlotOptions>();
  auto* cmd = app.add_subcommand("plot", "Draw the figures (PNG) of a run, learn or study directory");
  cmd->add_option("directory", opts->directory, "Directory written by simulate, learn or study")->required();
  cmd->add_option("-o,--output", opts->output, "Where to write the PNGs (default: the directory itself)");
  cmd->callback([opts] {
    const int code = runPlotScript(opts->directory, opts->output);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace trispace::cli
