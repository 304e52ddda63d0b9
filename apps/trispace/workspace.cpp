// trispace workspace MODEL|EXPERIMENT --grid SPEC [--conditions ...] [-o DIR] [--jobs N]: evaluate the
// workspace conditions and metrics over a grid of configurations (docs/workspace.md). Under
// mpirun the points are split over the ranks and rank 0 writes everything, in index order.
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <thread>

#include "cli_util.hpp"
#include "cluster.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "trispace/io/experiment_io.hpp"
#include "trispace/io/run_io.hpp"
#include "trispace/io/workspace_io.hpp"

namespace trispace::cli {

namespace {

struct WorkspaceOptions {
  std::string source, grid, conditions = "all", output;
  std::vector<std::string> wrenches;
  double threshold = 0.01;
  int jobs = 0;
  bool quiet = false, noPlots = false;
  ModelOptions model;
};

// Points evaluated between two exchanges: bounds the memory and paces the progress bar.
constexpr std::uint64_t kChunk = 1u << 16;

bool isExperiment(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return false;
  std::ifstream in(path);
  const std::regex key("^model\\s*:");
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, key)) return true;
  return false;
}

// "LINK:fx,fy,fz[,mx,my,mz][@px,py,pz]": force (and moment) in the world frame at a point of the link
// (its frame; default its origin).
ExternalWrench parseWrench(const Model& model, const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw ConfigError("--wrench: '" + text + "': expected LINK:fx,fy,fz[,mx,my,mz][@px,py,pz]");
  ExternalWrench w;
  const std::string link = text.substr(0, colon);
  w.link = model.linkNumber(link);
  if (w.link < 1) throw ConfigError("--wrench: '" + text + "': '" + link + "' is not a link of " + model.name);
  std::string rest = text.substr(colon + 1);
  const auto at = rest.find('@');
  if (at != std::string::npos) {
    w.point = parseVectorOption(rest.substr(at + 1), "--wrench point", 3);
    rest = rest.substr(0, at);
  }
  const int count = 1 + static_cast<int>(std::count(rest.begin(), rest.end(), ','));
  if (count != 3 && count != 6)
    throw ConfigError("--wrench: '" + text + "': expected 3 force components or 6 (force, then moment)");
  const VecX v = parseVectorOption(rest, "--wrench", count);
  w.force = v.head<3>();
  if (count == 6) w.moment = v.tail<3>();
  return w;
}

void run(const WorkspaceOptions& opts) {
  std::shared_ptr<const Model> model;
  VecX base;
  if (isExperiment(opts.source)) {
    const Experiment ex = loadExperiment(opts.source);
    model = ex.model;
    base = ex.run.q0.size() == model->n ? ex.run.q0 : model->qInitial;
  } else {
    model = std::make_shared<const Model>(loadModelWith(opts.source, opts.model));
    base = model->qInitial;
  }
  const Grid grid = parseGrid(*model, opts.grid, base);
  WorkspaceSettings settings;
  settings.conditions = parseConditions(opts.conditions);
  settings.interferenceThreshold = opts.threshold;
  for (const auto& w : opts.wrenches) settings.wrenches.push_back(parseWrench(*model, w));
  const int jobs = jobsOrDefault(opts.jobs);
  const std::string dir = opts.output.empty() ? "results/workspace-" + model->name : opts.output;

  const auto start = std::chrono::steady_clock::now();
  GridEvaluator evaluator(*model, settings, jobs);
  const std::uint64_t total = grid.size();
  const int ranks = cluster::size(), me = cluster::rank();
  std::ofstream csv;
  if (cluster::root()) {
    createOutputDirectory(dir);
    csv.open(dir + "/workspace.csv");
    if (!csv) throw ConfigError("cannot write " + dir + "/workspace.csv");
    csv << workspaceCsvHeader(*model, settings.conditions);
    std::cout << "workspace of " << model->name << ": " << total << " points on " << cluster::describe() << " x "
              << jobs << " threads\n";
  }
  ProgressBar bar("workspace " + model->name, !opts.quiet && cluster::root());
  // Each rank evaluates and formats its share of every chunk on its threads; rank 0 writes the
  // parts in rank order, so the file is the same whatever the number of ranks and threads.
  WorkspaceStats stats;
  std::vector<PointResult> mine;
  std::vector<std::string> texts(static_cast<size_t>(jobs));
  std::vector<WorkspaceStats> partStats(static_cast<size_t>(jobs));
  for (std::uint64_t begin = 0; begin < total; begin += kChunk) {
    const std::uint64_t len = std::min(kChunk, total - begin);
    const std::uint64_t from = begin + len * me / ranks, to = begin + len * (me + 1) / ranks;
    mine.resize(to - from);
    evaluator.evaluate(grid, from, to, mine.data());
    auto format = [&](size_t t) {
      texts[t].clear();
      VecX q(model->n);
      const std::uint64_t a = mine.size() * t / texts.size(), b = mine.size() * (t + 1) / texts.size();
      for (std::uint64_t i = a; i < b; ++i) {
        grid.point(from + i, q);
        appendWorkspaceCsvRow(texts[t], from + i, q, mine[i], settings.conditions);
        partStats[t].add(mine[i], settings.conditions);
      }
    };
    std::vector<std::thread> pool;
    for (size_t t = 1; t < texts.size(); ++t) pool.emplace_back(format, t);
    format(0);
    for (auto& th : pool) th.join();
    std::string text;
    for (const auto& t : texts) text += t;
    const std::vector<std::string> parts = cluster::gather(text);
    if (!cluster::root()) continue;
    for (const std::string& part : parts) csv << part;
    bar.update(static_cast<double>(begin + len), static_cast<double>(total));
  }
  bar.finish();
  for (const auto& p : partStats) stats.merge(p);
  const std::vector<std::string> allStats =
      cluster::gather(std::string(reinterpret_cast<const char*>(&stats), sizeof stats));
  if (!cluster::root()) return;
  stats = WorkspaceStats{};
  for (const std::string& part : allStats) {
    WorkspaceStats s;
    std::memcpy(&s, part.data(), sizeof s);
    stats.merge(s);
  }
  csv.close();
  WorkspaceRunInfo info{opts.source, opts.grid,
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), ranks, jobs};
  const nlohmann::json summary = workspaceSummary(*model, grid, settings, stats, info);
  std::ofstream(dir + "/summary.json") << summary.dump(2) << "\n";
  std::cout << "  fraction satisfying: " << summary["fraction"].dump() << "\n  " << info.wallTimeS << " s, "
            << summary["points_per_second"].get<double>() << " points/s\n  wrote " << dir
            << "/workspace.csv and summary.json\n";
  if (!opts.noPlots) {
    const int code = runPlotScript(dir, "");
    if (code != 0) std::cerr << "trispace workspace: plotting failed (exit " << code << "); the data are written\n";
  }
}

}  // namespace

void registerWorkspace(CLI::App& app) {
  auto opts = std::make_shared<WorkspaceOptions>();
  auto* cmd = app.add_subcommand("workspace", "Evaluate workspace conditions (static, wrench closure, interference, "
                                              "dexterity) over a grid of configurations");
  cmd->add_option("source", opts->source, "Model (YAML or CASPR directory) or experiment file")->required();
  cmd->add_option("--grid", opts->grid, "Grid, e.g. 'q1=-1:1:11,q2=0:1:5' or 'rest=5' (docs/workspace.md)")->required();
  cmd->add_option("--conditions", opts->conditions,
                  "Comma-separated: static, wrench_closure, interference, dexterity, all (default all)");
  cmd->add_option("--wrench", opts->wrenches,
                  "External wrench for the static condition: LINK:fx,fy,fz[,mx,my,mz][@px,py,pz] (repeatable)");
  cmd->add_option("--threshold", opts->threshold, "Interference: smallest allowed distance, m (default 0.01)");
  addOutputDirectoryOption(cmd, opts->output, "results/workspace-<model name>");
  addJobsOption(cmd, opts->jobs, "Threads per process");
  addQuietFlag(cmd, opts->quiet);
  cmd->add_flag("--no-plots", opts->noPlots, "Do not draw the figures");
  addModelOptions(cmd, opts->model);
  cmd->callback([opts] { run(*opts); });
}

}  // namespace trispace::cli
