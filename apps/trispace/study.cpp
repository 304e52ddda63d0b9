// trispace study STUDY [-o DIR] [--jobs N]: learn every experiment of a study, tabulate like Table II.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli_util.hpp"
#include "cluster.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "trispace/io/experiment_io.hpp"
#include "trispace/io/study_io.hpp"

namespace trispace::cli {

namespace {

struct StudyOptions {
  std::string study, output;
  std::vector<std::string> overrides;
  int jobs = 0;
  bool quiet = false, noPlots = false;
};

// The table lines of the rows one rank learned: "index\n" then each line as "size\nbytes".
std::string packLines(const std::vector<std::pair<size_t, StudyTableLines>>& rows) {
  std::string out;
  for (const auto& [i, l] : rows) {
    out += std::to_string(i) + "\n";
    for (const std::string* s : {&l.markdown, &l.learning, &l.csv}) out += std::to_string(s->size()) + "\n" + *s;
  }
  return out;
}

void unpackLines(const std::string& in, std::vector<StudyTableLines>& rows) {
  size_t at = 0;
  auto number = [&] {
    const size_t nl = in.find('\n', at);
    const size_t v = std::stoull(in.substr(at, nl - at));
    at = nl + 1;
    return v;
  };
  while (at < in.size()) {
    StudyTableLines& l = rows.at(number());
    for (std::string* s : {&l.markdown, &l.learning, &l.csv}) {
      const size_t n = number();
      *s = in.substr(at, n);
      at += n;
    }
  }
}

}  // namespace

void registerStudy(CLI::App& app) {
  auto opts = std::make_shared<StudyOptions>();
  auto* cmd = app.add_subcommand("study", "Learn every experiment of a study and tabulate it like the paper's Table II");
  cmd->add_option("study", opts->study, "Study file (YAML), e.g. studies/table2.yaml")->required();
  addOutputDirectoryOption(cmd, opts->output, "results/<study name>");
  addOverridesOption(cmd, opts->overrides, "a field of every experiment");
  addJobsOption(cmd, opts->jobs);
  addQuietFlag(cmd, opts->quiet, "No progress bars");
  cmd->add_flag("--no-plots", opts->noPlots, "Do not draw the figures of each row");
  cmd->callback([opts] {
    const auto start = std::chrono::steady_clock::now();
    const Study study = loadStudy(opts->study);
    const std::string dir = opts->output.empty() ? "results/" + study.name : opts->output;
    const int jobs = jobsOrDefault(opts->jobs);
    // Every row is read and checked before the first is learned, so a bad row (or one that needs
    // more memory than there is) stops the study before it writes anything.
    std::vector<StudyRowResult> results;
    for (const auto& row : study.rows) {
      std::vector<std::string> overrides = row.overrides;
      overrides.insert(overrides.end(), opts->overrides.begin(), opts->overrides.end());
      results.push_back(StudyRowResult{row, loadExperiment(row.experimentPath, overrides), {}});
      requireMemoryToLearn(results.back().experiment);
    }
    // Under mpirun, row i is learned by rank i mod size; rank 0 gathers the table lines.
    std::vector<std::pair<size_t, StudyTableLines>> mine;
    for (size_t i = 0; i < results.size(); ++i) {
      if (static_cast<int>(i % static_cast<size_t>(cluster::size())) != cluster::rank()) continue;
      StudyRowResult& r = results[i];
      const StudyRow& row = r.row;
      ProgressBar bar(row.name, !opts->quiet && cluster::size() == 1);
      if (row.learn)
        r.outputs = learnAndCompare(r.experiment, jobs, [&](const LearningProgress& p) {
          std::ostringstream extra;
          extra << "iteration " << p.iteration << "/" << p.iterations << ", best P " << p.bestP;
          bar.update(p.evaluations, p.plannedEvaluations, extra.str());
        });
      else
        r.outputs = runWithoutLearning(r.experiment);
      bar.finish();
      writeLearnOutputs(dir + "/" + row.name, r.experiment, r.outputs);
      if (row.learn)
        std::cout << row.name << ": P " << r.outputs.learning.P0 << " -> " << r.outputs.learning.PStar << " ("
                  << r.outputs.learning.wallTimeS << " s); before " << (r.outputs.before.success ? "success" : "FAILURE")
                  << ", after " << (r.outputs.after.success ? "success" : "FAILURE") << "\n";
      else
        std::cout << row.name << ": not learned; " << (r.outputs.before.success ? "success" : "FAILURE") << "\n";
      mine.emplace_back(i, studyTableLines(r));
      // The tables need only the metrics: the logs are on disk, and memory holds one row's at a time.
      r.outputs.before.log = RunLog{};
      r.outputs.after.log = RunLog{};
    }
    const std::vector<std::string> parts = cluster::gather(packLines(mine));
    if (!cluster::root()) return;
    std::vector<StudyTableLines> lines(study.rows.size());
    for (const std::string& part : parts) unpackLines(part, lines);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ofstream(dir + "/table.md") << studyTableMarkdown(study, lines, wall);
    std::ofstream(dir + "/table.csv") << studyTableCsv(lines);
    std::cout << "wrote " << dir << "/table.md and table.csv (" << wall << " s)\n";
    if (!opts->noPlots) {
      const int code = runPlotScript(dir, "");
      if (code != 0) std::cerr << "trispace study: plotting failed (exit " << code << "); the tables are written\n";
    }
  });
}

}  // namespace trispace::cli
