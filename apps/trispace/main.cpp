// trispace: model, simulate and control redundantly actuated cable-driven robots.
#include <iostream>

#include "cluster.hpp"
#include "commands.hpp"
#include "trispace/base/errors.hpp"

namespace {
// One rank's error ends the whole MPI job (the others would wait for it in a collective).
int failed(int code) {
  if (trispace::cluster::size() > 1) trispace::cluster::abort(code);
  return code;
}
}  // namespace

int main(int argc, char** argv) {
  trispace::cluster::init(argc, argv);
  CLI::App app{"trispace: tri-space operational control of multilink and hybrid cable robots"};
  app.require_subcommand(1);
  trispace::cli::registerInspect(app);
  trispace::cli::registerSimulate(app);
  trispace::cli::registerRun(app);
  trispace::cli::registerVirtualRobot(app);
  trispace::cli::registerLearn(app);
  trispace::cli::registerStudy(app);
  trispace::cli::registerWorkspace(app);
  trispace::cli::registerCalibrate(app);
  trispace::cli::registerIdentify(app);
  trispace::cli::registerExcite(app);
  trispace::cli::registerExportMjcf(app);
  trispace::cli::registerExportUrdf(app);
  trispace::cli::registerConvert(app);
  trispace::cli::registerPlot(app);
  trispace::cli::registerView(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    trispace::cluster::finalize();
    return code;
  } catch (const trispace::Error& e) {
    std::cerr << "trispace: " << e.what() << "\n";
    return failed(2);
  } catch (const std::exception& e) {
    std::cerr << "trispace: unexpected error: " << e.what() << "\n";
    return failed(3);
  }
  trispace::cluster::finalize();
  return 0;
}
