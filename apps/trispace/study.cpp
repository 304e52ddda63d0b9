// trispace study STUDY [-o DIR] [--jobs N]: learn every experiment of a study, tabulate like Table II.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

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

}  // namespace

void registerStudy(CLI::App& app) {
  auto opts = std::make_shared<StudyOptions>();
  auto* cmd = app.add_subcommand("study", "Learn every experiment of a study and tabulate it like the paper's Table II");
  cmd->add_option("study", opts->study, "Study file (YAML), e.g. studies/table2.yaml")->required();
  cmd->add_option("-o,--output", opts->output, "Output directory (default: results/<study name>)");
  cmd->add_option("--set", opts->overrides, "Override a field of every experiment: key.path=value (repeatable)");
  cmd->add_option("-j,--jobs", opts->jobs, "Parallel evaluations (default: the number of cores)");
  cmd->add_flag("-q,--quiet", opts->quiet, "No progress bars");
  cmd->add_flag("--no-plots", opts->noPlots, "Do not draw the figures of each row");
  cmd->callback([opts] {
    const auto start = std::chrono::steady_clock::now();
    const Study study = loadStudy(opts->study);
    const std::string dir = opts->output.empty() ? "results/" + study.name : opts->output;
    const int jobs = opts->jobs > 0 ? opts->jobs : defaultJobs();
    // Every row is read and checked before the first is learned, so a bad row (or one that needs
    // more memory than there is) stops the study before it writes anything.
    std::vector<StudyRowResult> results;
    for (const auto& row : study.rows) {
      std::vector<std::string> overrides = row.overrides;
      overrides.insert(overrides.end(), opts->overrides.begin(), opts->overrides.end());
      results.push_back(StudyRowResult{row, loadExperiment(row.experimentPath, overrides), {}});
      requireMemoryToLearn(results.back().experiment);
    }
    for (StudyRowResult& r : results) {
      const StudyRow& row = r.row;
      ProgressBar bar(row.name, !opts->quiet);
      r.outputs = learnAndCompare(r.experiment, jobs, [&](const LearningProgress& p) {
        std::ostringstream extra;
        extra << "iteration " << p.iteration << "/" << p.iterations << ", best P " << p.bestP;
        bar.update(p.evaluations, p.plannedEvaluations, extra.str());
      });
      bar.finish();
      writeLearnOutputs(dir + "/" + row.name, r.experiment, r.outputs);
      std::cout << row.name << ": P " << r.outputs.learning.P0 << " -> " << r.outputs.learning.PStar << " ("
                << r.outputs.learning.wallTimeS << " s); before " << (r.outputs.before.success ? "success" : "FAILURE")
                << ", after " << (r.outputs.after.success ? "success" : "FAILURE") << "\n";
      // The tables need only the metrics: the logs are on disk, and memory holds one row's at a time.
      r.outputs.before.log = RunLog{};
      r.outputs.after.log = RunLog{};
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ofstream(dir + "/table.md") << studyTableMarkdown(study, results, wall);
    std::ofstream(dir + "/table.csv") << studyTableCsv(results);
    std::cout << "wrote " << dir << "/table.md and table.csv (" << wall << " s)\n";
    if (!opts->noPlots) {
      const int code = runPlotScript(dir, "");
      if (code != 0) std::cerr << "trispace study: plotting failed (exit " << code << "); the tables are written\n";
    }
  });
}

}  // namespace trispace::cli
