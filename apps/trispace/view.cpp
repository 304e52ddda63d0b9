// trispace view DIR [-o FILE.html]: the 3D replay of a run or learn directory as one
// self-contained HTML page (three.js bundled in, the run's frames embedded), opened from disk.
// The page template is built from viewer/ by the build (BUILD/viewer/viewer.html); docs/viewer.md.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "trispace/io/replay.hpp"

namespace trispace::cli {

namespace {

namespace fs = std::filesystem;

// Where the page template's data goes (viewer/src/page.html).
constexpr const char* kDataMarker = "__TRISPACE_REPLAY_DATA__";

struct ViewOptions {
  std::string directory;
  std::string output;
  ReplayOptions replay;
};

// TRISPACE_VIEWER_PAGE if set, else BUILD/viewer/viewer.html beside BUILD/apps/trispace/trispace.
std::string pageTemplatePath() {
  if (const char* env = std::getenv("TRISPACE_VIEWER_PAGE"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return (exe.parent_path().parent_path().parent_path() / "viewer" / "viewer.html").string();
}

std::string readPageTemplate() {
  const std::string path = pageTemplatePath();
  std::ifstream in(path);
  if (!in)
    throw Error("view: the viewer page " + path +
                " is not built; it needs node and npm at build time (scripts/install-deps.sh installs them, then "
                "rebuild), or set TRISPACE_VIEWER_PAGE to a built viewer.html");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// JSON inside a <script> element: "</script" would end it and "<!--" change how it is parsed. In
// JSON a '<' can only be inside a string, where "\u003c" means the same.
std::string scriptSafe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

}  // namespace

void registerView(CLI::App& app) {
  auto opts = std::make_shared<ViewOptions>();
  auto* cmd = app.add_subcommand("view", "Write the 3D replay of a run or learn directory as one HTML page");
  cmd->add_option("directory", opts->directory, "Directory written by simulate, run or learn")->required();
  cmd->add_option("-o,--output", opts->output, "The page to write (default: DIR/replay.html)");
  cmd->add_option("--model", opts->replay.modelPath, "The model to draw (default: model.yaml of each run)");
  cmd->add_option("--max-frames", opts->replay.maxFrames, "Longer runs are sampled evenly down to this many frames")
      ->check(CLI::Range(2, 1000000));
  cmd->callback([opts] {
    const nlohmann::json replay = replayDirectory(opts->directory, opts->replay);
    std::string page = readPageTemplate();
    const size_t marker = page.find(kDataMarker);
    if (marker == std::string::npos)
      throw Error("view: " + pageTemplatePath() + " has no " + kDataMarker + " (not a trispace viewer page)");
    page.replace(marker, std::string(kDataMarker).size(), scriptSafe(replay.dump()));
    const std::string output = opts->output.empty() ? opts->directory + "/replay.html" : opts->output;
    std::ofstream out(output, std::ios::binary);
    if (!out || !(out << page) || !out.flush()) throw Error("view: cannot write " + output);
    int frames = 0;
    for (const auto& run : replay["runs"]) frames += run["frames"].get<int>();
    std::cout << "wrote " << output << " (" << replay["runs"].size() << " run(s), " << frames << " frames, "
              << std::fixed << std::setprecision(1) << static_cast<double>(page.size()) / 1e6
              << " MB); open it in a browser\n";
  });
}

}  // namespace trispace::cli
