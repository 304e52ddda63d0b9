// trispace: model, simulate and control redundantly actuated cable-driven robots.
#include <iostream>

#include "commands.hpp"
#include "trispace/model/errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{"trispace: tri-space operational control of multilink and hybrid cable robots"};
  app.require_subcommand(1);
  trispace::cli::registerInspect(app);
  trispace::cli::registerSimulate(app);
  trispace::cli::registerRun(app);
  trispace::cli::registerVirtualRobot(app);
  trispace::cli::registerLearn(app);
  trispace::cli::registerStudy(app);
  trispace::cli::registerExportMjcf(app);
  trispace::cli::registerConvert(app);
  trispace::cli::registerPlot(app);
  trispace::cli::registerView(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const trispace::Error& e) {
    std::cerr << "trispace: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "trispace: unexpected error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
