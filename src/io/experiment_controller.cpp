// The `control:` section of an experiment file: which controller (`type`), the reactive
// controller's gains, avoidance terms and QP settings, and the computed-torque baselines'.
#include "experiment_sections.hpp"

#include <algorithm>

namespace trispace::io {

namespace {

// A scalar or a list: a gain on every row, or one per row.
VecX readPerRow(const YamlNode& node, int size) {
  if (node.isScalar()) return VecX::Constant(size, node.asPositive());
  VecX v = node.asVector(size);
  if ((v.array() <= 0.0).any()) node.fail("every value must be positive");
  return v;
}

void readCommon(const YamlNode& node, AvoidanceCommon& c) {
  c.enabled = node.has("enabled") ? node["enabled"].asBool() : true;
  if (node.has("k1")) c.k1 = node["k1"].asPositive();
  if (node.has("hard")) c.hard = node["hard"].asBool();
  if (node.has("hard_rate")) c.hardRate = node["hard_rate"].asNonNegative();
}

SegmentOwner linkOwner(const YamlNode& node, const Model& model) {
  const int link = model.linkNumber(node.asString());
  if (link <= 0) node.fail("'" + node.asString() + "' is not a link of the model");
  return {SegmentOwner::Kind::Link, link};
}

void readInterference(const YamlNode& node, const Model& model, InterferenceSettings& s) {
  node.allowKeys({"enabled", "k1", "hard", "hard_rate", "buffer", "lambda_w", "hard_limit", "hard_margin", "cables",
                  "links", "link_pairs"});
  readCommon(node, s.common);
  if (node.has("buffer")) s.buffer = node["buffer"].asPositive();
  if (node.has("lambda_w")) s.lambdaW = node["lambda_w"].asPositive();
  if (node.has("hard_limit")) s.hardLimit = node["hard_limit"].asNonNegative();
  if (node.has("hard_margin")) s.hardMargin = node["hard_margin"].asNonNegative();
  std::vector<int> cables;
  if (!node.has("cables") || (node["cables"].isScalar() && node["cables"].asString() == "all")) {
    for (int c = 0; c < model.m; ++c) cables.push_back(c);
  } else {
    const YamlNode list = node["cables"];
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string name = list.at(i).asString();
      int found = -1;
      for (int c = 0; c < model.m; ++c)
        if (model.cables[c].name == name) found = c;
      if (found < 0) list.at(i).fail("'" + name + "' is not a cable of the model");
      cables.push_back(found);
    }
  }
  s.pairs.clear();
  if (node.has("links")) {
    const YamlNode links = node["links"];
    for (size_t i = 0; i < links.size(); ++i) {
      const SegmentOwner link = linkOwner(links.at(i), model);
      // A cable attached to the link touches it by construction: its distance is the
      // attachment's offset, not an interference to avoid, so that pair is left out.
      for (int c : cables) {
        const auto& points = model.cables[c].attachments;
        const bool attached = std::any_of(points.begin(), points.end(), [&](const Attachment& a) { return a.link == link.index; });
        if (!attached) s.pairs.push_back({{SegmentOwner::Kind::Cable, c}, link});
      }
    }
  }
  if (node.has("link_pairs")) {
    const YamlNode pairs = node["link_pairs"];
    for (size_t i = 0; i < pairs.size(); ++i) {
      const YamlNode pair = pairs.at(i);
      if (pair.size() != 2) pair.fail("a link pair is a list of two link names");
      s.pairs.push_back({linkOwner(pair.at(0), model), linkOwner(pair.at(1), model)});
    }
  }
  if (s.common.enabled && s.pairs.empty()) node.fail("interference needs 'links' (cable-link pairs) or 'link_pairs'");
}
}  // namespace

void readController(const YamlNode& node, const Model& model, Experiment& ex) {
  node.allowKeys({"frequency", "kp", "kd", "alpha", "beta", "d", "wq", "wa", "pinv", "null_space",
                  "monitor_manipulability", "manipulability", "interference", "joint_limits", "qp", "type",
                  "computed_torque"});
  ControllerSettings& c = ex.controller;
  if (node.has("type")) {
    const std::string t = node["type"].asString();
    if (!parseControllerType(t, c.type))
      node["type"].fail("unknown controller type '" + t +
                        "' (expected tri_space, computed_torque_joint or computed_torque_operational)");
  }
  if (node.has("computed_torque")) {
    const YamlNode ct = node["computed_torque"];
    ct.allowKeys({"distribution", "joint_kp", "joint_kd", "null_space"});
    ComputedTorqueSettings& s = c.computedTorque;
    if (ct.has("distribution")) {
      const std::string d = ct["distribution"].asString();
      if (!parseDistributionMethod(d, s.distribution))
        ct["distribution"].fail("unknown tension distribution '" + d +
                                "' (expected min_2_norm, min_1_norm, min_inf_norm, closed_form, "
                                "improved_closed_form or puncture)");
    }
    if (ct.has("joint_kp")) s.jointKp = readPerRow(ct["joint_kp"], model.n);
    if (ct.has("joint_kd")) s.jointKd = readPerRow(ct["joint_kd"], model.n);
    if (ct.has("null_space")) {
      const YamlNode ns = ct["null_space"];
      ns.allowKeys({"kp", "kd"});
      if (ns.has("kp")) s.nullSpaceKp = ns["kp"].asNonNegative();
      if (ns.has("kd")) s.nullSpaceKd = ns["kd"].asNonNegative();
    }
  }
  if (node.has("frequency")) ex.run.frequency = node["frequency"].asPositive();
  if (node.has("kp")) c.kp = readPerRow(node["kp"], model.r);
  if (node.has("kd")) c.kd = readPerRow(node["kd"], model.r);
  if (node.has("wq")) c.wq = readPerRow(node["wq"], model.n);
  if (node.has("wa")) c.wa = readPerRow(node["wa"], model.m + model.p);
  const double alpha = node.has("alpha") ? node["alpha"].asPositive() : 1e-6;
  const double beta = node.has("beta") ? node["beta"].asNonNegative() : 0.0;
  ex.theta0 = ReactiveController::defaultTheta(model, alpha, beta);
  if (node.has("d")) ex.theta0.head(model.n) = node["d"].asVector(model.n);
  if (node.has("pinv")) {
    const YamlNode p = node["pinv"];
    p.allowKeys({"epsilon", "damping"});
    if (p.has("epsilon")) c.pinvEpsilon = p["epsilon"].asPositive();
    if (p.has("damping")) c.pinvDamping = p["damping"].asPositive();  // 0 would leave a singular J undamped
  }
  if (node.has("monitor_manipulability")) c.monitorManipulability = node["monitor_manipulability"].asBool();
  if (node.has("null_space")) {  // an extension beyond the paper, off by default (docs/controller.md)
    const YamlNode ns = node["null_space"];
    ns.allowKeys({"kp", "kd"});
    if (ns.has("kp")) c.nullSpaceKp = ns["kp"].asNonNegative();
    if (ns.has("kd")) c.nullSpaceKd = ns["kd"].asNonNegative();
  }
  if (node.has("manipulability")) {
    const YamlNode m = node["manipulability"];
    m.allowKeys({"enabled", "k1", "hard", "hard_rate", "weight", "hard_min", "hard_margin"});
    readCommon(m, c.manipulability.common);
    if (m.has("weight")) c.manipulability.weight = m["weight"].asNonNegative();
    if (m.has("hard_min")) c.manipulability.hardMin = m["hard_min"].asDouble();
    if (m.has("hard_margin")) c.manipulability.hardMargin = m["hard_margin"].asNonNegative();
  }
  if (node.has("interference")) readInterference(node["interference"], model, c.interference);
  if (node.has("joint_limits")) {
    const YamlNode j = node["joint_limits"];
    j.allowKeys({"enabled", "k1", "hard", "hard_rate", "buffer_fraction", "weight", "hard_margin"});
    readCommon(j, c.jointLimits.common);
    if (j.has("buffer_fraction")) c.jointLimits.bufferFraction = j["buffer_fraction"].asNonNegative();
    if (j.has("weight")) c.jointLimits.weight = j["weight"].asNonNegative();
    if (j.has("hard_margin")) c.jointLimits.hardMargin = j["hard_margin"].asNonNegative();
  }
  if (node.has("qp")) {
    const YamlNode q = node["qp"];
    q.allowKeys({"formulation", "max_iterations", "feasibility_tol", "dependency_tol"});
    if (q.has("formulation")) {
      const std::string f = q["formulation"].asString();
      if (f == "auto") c.qpFormulation = QpFormulation::Automatic;
      else if (f == "full") c.qpFormulation = QpFormulation::Full;
      else if (f == "reduced") c.qpFormulation = QpFormulation::Reduced;
      else q["formulation"].fail("unknown QP formulation '" + f + "' (expected auto, full or reduced)");
    }
    if (q.has("max_iterations")) c.qp.maxIterations = readCount(q["max_iterations"]);
    if (q.has("feasibility_tol")) c.qp.feasibilityTol = q["feasibility_tol"].asPositive();
    if (q.has("dependency_tol")) c.qp.dependencyTol = q["dependency_tol"].asPositive();
  }
}

}  // namespace trispace::io
