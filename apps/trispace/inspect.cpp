// trispace inspect MODEL [--q ...] [--qdot ...] [--json]: a model's terms at one state.
#include <iomanip>
#include <iostream>

#include "cli_util.hpp"
#include "commands.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/io/json.hpp"
#include "trispace/io/model_io.hpp"

namespace trispace::cli {

namespace {

struct InspectOptions {
  std::string model;
  ModelOptions modelOptions;
  std::string q, qdot;
  bool json = false;
};

nlohmann::json inspectJson(const Model& model, const Data& data) {
  nlohmann::json out;
  out["n"] = model.n;
  out["m"] = model.m;
  out["p"] = model.p;
  out["r"] = model.r;
  out["q"] = toJson(data.q);
  out["qdot"] = toJson(data.qdot);
  out["cable_lengths"] = toJson(data.l);
  out["L"] = toJson(data.L);
  out["M"] = toJson(data.M);
  out["C"] = toJson(data.C);
  out["G"] = toJson(data.G);
  out["B"] = toJson(data.B);
  out["x"] = toJson(data.x);
  out["J"] = toJson(data.J);
  out["Jdot_qdot"] = toJson(data.Jdot_qdot);
  return out;
}

void printSummary(const Model& model, const Data& data) {
  const Eigen::IOFormat row(6, 0, ", ", "\n", "    [", "]");
  std::cout << std::setprecision(6);
  std::cout << "model " << model.name << ": n = " << model.n << " joints, m = " << model.m << " cables, p = " << model.p
            << " active joints, r = " << model.r << " operational\n";
  std::cout << "links:";
  for (const auto& link : model.links)
    std::cout << " " << link.name << " (" << jointTypeName(link.joint.type) << (link.joint.actuated ? ", active" : "")
              << ")";
  std::cout << "\nq     = " << data.q.transpose().format(row) << "\nqdot  = " << data.qdot.transpose().format(row)
            << "\nx     = " << data.x.transpose().format(row) << "\ncable lengths l =\n"
            << data.l.transpose().format(row) << "\nL = dl/dq (m x n) =\n" << data.L.format(row)
            << "\nJ = dx/dq (r x n) =\n" << data.J.format(row) << "\nJdot qdot =\n"
            << data.Jdot_qdot.transpose().format(row) << "\nM (n x n) =\n" << data.M.format(row) << "\nC =\n"
            << data.C.transpose().format(row) << "\nG =\n" << data.G.transpose().format(row)
            << "\nB = [-L^T A] (n x (m + p)) =\n" << data.B.format(row) << "\n";
}

}  // namespace

void registerInspect(CLI::App& app) {
  auto opts = std::make_shared<InspectOptions>();
  auto* cmd = app.add_subcommand("inspect", "Print a model's terms (l, L, x, J, Jdot qdot, M, C, G, B) at a state");
  cmd->add_option("model", opts->model, "Model file (YAML) or CASPR model directory")->required();
  addModelOptions(cmd, opts->modelOptions);
  cmd->add_option("--q", opts->q, "Joint positions, comma-separated (default: the model's q_initial)");
  cmd->add_option("--qdot", opts->qdot, "Joint velocities, comma-separated (default: zero)");
  cmd->add_flag("--json", opts->json, "Print one JSON object instead of a readable summary");
  cmd->callback([opts] {
    const Model model = loadModelWith(opts->model, opts->modelOptions);
    Data data(model);
    const VecX q = opts->q.empty() ? model.qInitial : parseVectorOption(opts->q, "--q", model.n);
    const VecX qdot = opts->qdot.empty() ? VecX::Zero(model.n) : parseVectorOption(opts->qdot, "--qdot", model.n);
    updateModel(model, data, q, qdot);
    // Not an error here: the model is a valid description; a simulation from q would refuse it.
    const std::string singular = singularMassMatrixReport(model, q);
    if (!singular.empty()) std::cerr << "trispace: warning: " << singular << "\n";
    if (opts->json) {
      std::cout << std::setprecision(17) << inspectJson(model, data).dump() << "\n";
    } else {
      printSummary(model, data);
    }
  });
}

}  // namespace trispace::cli
