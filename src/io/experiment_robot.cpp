// The `robot:` (the hardware-like robot) and `online:` (the watchdog) sections of an experiment
// file.
#include "experiment_sections.hpp"

namespace trispace::io {

namespace {

// A positive scale per link: one number for every link, or a list.
VecX readLinkScales(const YamlNode& node, int links) {
  const VecX v = node.isScalar() ? VecX::Constant(links, node.asPositive()) : node.asVector(links);
  if (!(v.array() > 0.0).all()) node.fail("scales must be positive");
  return v;
}
// Why the robot's own model cannot stand for the controller's (empty: it can): the same joints,
// links, cables and attachments, with their names, so that commands and feedback mean the same.
std::string structuralDifference(const Model& robot, const Model& controller) {
  if (robot.n != controller.n || robot.m != controller.m || robot.p != controller.p || robot.r != controller.r)
    return "it has n, m, p, r = " + std::to_string(robot.n) + ", " + std::to_string(robot.m) + ", " +
           std::to_string(robot.p) + ", " + std::to_string(robot.r) + " against the controller's model's " +
           std::to_string(controller.n) + ", " + std::to_string(controller.m) + ", " + std::to_string(controller.p) +
           ", " + std::to_string(controller.r);
  if (robot.numLinks() != controller.numLinks()) return "its links differ in number";
  for (int k = 0; k < robot.numLinks(); ++k)
    if (robot.links[k].name != controller.links[k].name || robot.links[k].parent != controller.links[k].parent ||
        robot.links[k].joint.type != controller.links[k].joint.type)
      return "link " + std::to_string(k + 1) + " ('" + robot.links[k].name + "') differs in name or joint";
  for (int i = 0; i < robot.m; ++i) {
    const Cable &a = robot.cables[i], &b = controller.cables[i];
    if (a.name != b.name || a.attachments.size() != b.attachments.size())
      return "cable " + std::to_string(i + 1) + " ('" + a.name + "') differs in name or number of attachments";
    for (size_t j = 0; j < a.attachments.size(); ++j)
      if (a.attachments[j].link != b.attachments[j].link)
        return "cable '" + a.name + "' attachment " + std::to_string(j) + " is on another link";
  }
  return {};
}

}  // namespace

// The hardware-like robot (docs/experiment-format.md, `robot:`); every effect is off by default.
void readRobot(const YamlNode& node, Experiment& ex, const std::function<Model(const std::string&)>& loadModel) {
  node.allowKeys({"model", "rate", "physics_rate", "settle_time", "mismatch", "cables", "friction", "winch", "encoder",
                  "load_cells", "latency", "mocap", "joint_encoders", "imu"});
  RobotSettings& r = ex.robot;
  const Model& model = *ex.model;
  if (node.has("model")) {
    const YamlNode mn = node["model"];
    try {
      r.model = std::make_shared<const Model>(loadModel(mn.asString()));
    } catch (const ModelError& e) {
      mn.fail(std::string("cannot load the robot's model: ") + e.what());
    }
    const std::string why = structuralDifference(*r.model, model);
    if (!why.empty()) mn.fail("the robot's model is not the controller's robot: " + why);
  }
  if (node.has("rate")) r.rate = node["rate"].asPositive();
  if (node.has("physics_rate")) r.physicsRate = node["physics_rate"].asPositive();
  if (node.has("settle_time")) r.settleTime = node["settle_time"].asNonNegative();
  if (node.has("mismatch")) {
    const YamlNode m = node["mismatch"];
    m.allowKeys({"mass_scale", "inertia_scale", "com_offset", "attachment_offset", "seed"});
    if (m.has("mass_scale")) r.mismatch.massScale = readLinkScales(m["mass_scale"], model.numLinks());
    if (m.has("inertia_scale")) r.mismatch.inertiaScale = readLinkScales(m["inertia_scale"], model.numLinks());
    if (m.has("com_offset")) {
      const YamlNode c = m["com_offset"];
      // [x, y, z] for every link, or one [x, y, z] per link.
      const bool perLink = c.isSequence() && c.size() > 0 && c.at(0).isSequence();
      if (perLink && static_cast<int>(c.size()) != model.numLinks())
        c.fail("com_offset: expected one [x, y, z] per link (" + std::to_string(model.numLinks()) + ")");
      for (int k = 0; k < model.numLinks(); ++k) r.mismatch.comOffset.push_back(perLink ? c.at(k).asVec3() : c.asVec3());
    }
    if (m.has("attachment_offset")) r.mismatch.attachmentOffset = m["attachment_offset"].asNonNegative();
    if (m.has("seed")) r.mismatch.seed = readSeed(m["seed"]);
  }
  if (node.has("cables")) {
    const YamlNode c = node["cables"];
    c.allowKeys({"stiffness", "damping"});
    if (c.has("stiffness")) r.cables.stiffness = c["stiffness"].asPositive();
    if (c.has("damping")) r.cables.damping = c["damping"].asNonNegative();
  }
  if (node.has("friction")) {
    const YamlNode f = node["friction"];
    f.allowKeys({"coulomb", "viscous", "velocity_epsilon", "side"});
    if (f.has("coulomb")) r.friction.coulomb = f["coulomb"].asNonNegative();
    if (f.has("viscous")) r.friction.viscous = f["viscous"].asNonNegative();
    if (f.has("velocity_epsilon")) r.friction.velocityEpsilon = f["velocity_epsilon"].asPositive();
    if (f.has("side")) {
      const std::string side = f["side"].asString();
      if (side == "arm") r.friction.side = FrictionSide::Arm;
      else if (side == "drum") r.friction.side = FrictionSide::Drum;
      else f["side"].fail("side: expected arm (on the arm's motion) or drum (between drum and attachment, loading the drive)");
    }
  }
  if (node.has("winch")) {
    const YamlNode w = node["winch"];
    w.allowKeys({"bandwidth_hz", "rate_limit", "tension_max", "force_feedforward", "interpolation", "drive"});
    if (w.has("interpolation")) {
      const std::string how = w["interpolation"].asString();
      if (how == "target_time") r.winch.interpolation = CommandInterpolation::TargetTime;
      else if (how == "period") r.winch.interpolation = CommandInterpolation::Period;
      else w["interpolation"].fail("interpolation: expected target_time (reach the lengths when the controller "
                                   "predicted them) or period (linear over one command period, as a CSP drive)");
    }
    if (w.has("drive")) {
      const YamlNode d = w["drive"];
      if (!d.isMap()) d.fail("drive: expected a mapping of the drive's numbers ({} for the defaults)");
      d.allowKeys({"drum_radius", "rotor_inertia", "output_inertia", "gear_ratio", "efficiency", "torque_constant",
                   "current_max", "viscous", "coulomb", "velocity_epsilon", "position_gain", "velocity_gain",
                   "velocity_integral_gain", "velocity_feedforward"});
      RobotDrive& v = r.winch.drive;
      v.enabled = true;
      if (d.has("drum_radius")) v.drumRadius = d["drum_radius"].asPositive();
      if (d.has("rotor_inertia")) v.rotorInertia = d["rotor_inertia"].asPositive();
      if (d.has("output_inertia")) v.outputInertia = d["output_inertia"].asNonNegative();
      if (d.has("gear_ratio")) v.gearRatio = d["gear_ratio"].asPositive();
      if (d.has("efficiency")) {
        v.efficiency = d["efficiency"].asPositive();
        if (v.efficiency > 1.0) d["efficiency"].fail("efficiency: expected a number in (0, 1]");
      }
      if (d.has("torque_constant")) v.torqueConstant = d["torque_constant"].asPositive();
      if (d.has("current_max")) v.currentMax = d["current_max"].asPositive();
      if (d.has("viscous")) v.viscous = d["viscous"].asNonNegative();
      if (d.has("coulomb")) v.coulomb = d["coulomb"].asNonNegative();
      if (d.has("velocity_epsilon")) v.velocityEpsilon = d["velocity_epsilon"].asPositive();
      if (d.has("position_gain")) v.positionGain = d["position_gain"].asPositive();
      if (d.has("velocity_gain")) v.velocityGain = d["velocity_gain"].asPositive();
      if (d.has("velocity_integral_gain")) v.velocityIntegralGain = d["velocity_integral_gain"].asNonNegative();
      if (d.has("velocity_feedforward")) v.velocityFeedforward = d["velocity_feedforward"].asBool();
      // The drive's loop and current limit replace the first-order loop's bandwidth and limits.
      for (const char* key : {"bandwidth_hz", "rate_limit", "tension_max"})
        if (w.has(key))
          w[key].fail(std::string(key) + " belongs to the first-order winch; with winch.drive the drive's loop "
                      "gains and current limit set how the winch follows and yields");
    }
    if (w.has("bandwidth_hz")) r.winch.bandwidthHz = w["bandwidth_hz"].asPositive();
    if (w.has("rate_limit")) r.winch.rateLimit = w["rate_limit"].asPositive();
    if (w.has("tension_max")) r.winch.tensionMax = w["tension_max"].asPositive();
    if (w.has("force_feedforward")) r.winch.forceFeedforward = w["force_feedforward"].asBool();
  }
  if (node.has("encoder")) {
    const YamlNode e = node["encoder"];
    e.allowKeys({"resolution", "noise_std", "stretch_compensation"});
    if (e.has("resolution")) r.sensors.encoderResolution = e["resolution"].asPositive();
    if (e.has("stretch_compensation")) r.sensors.stretchCompensation = e["stretch_compensation"].asBool();
    if (e.has("noise_std")) r.sensors.encoderNoiseStd = e["noise_std"].asNonNegative();
  }
  if (node.has("load_cells")) {
    const YamlNode l = node["load_cells"];
    l.allowKeys({"noise_std", "average"});
    r.sensors.loadCells = true;
    if (l.has("noise_std")) r.sensors.loadCellNoiseStd = l["noise_std"].asNonNegative();
    if (l.has("average")) {
      r.sensors.loadCellAverage = l["average"].asPositive();
      if (!r.elastic())
        l["average"].fail("average integrates the cables' tension: give cables.stiffness (elastic cables)");
    }
  }
  // The arm's sensors (docs/experiment-format.md): each reaches the controller's Kalman filter,
  // which fuses it with the noise given here (sensing.arm); the finite difference cannot.
  ArmSensing& arm = ex.sensing.arm;
  arm = ArmSensing{};
  const bool kalman = ex.sensing.estimator == EstimatorType::Kalman && !ex.sensing.perfect;
  auto needsKalman = [&](const YamlNode& n, const char* what) {
    if (!kalman)
      n.fail(std::string(what) + " is fused by the Kalman filter: give sensing.estimator: kalman (and the lengths' "
             "noise the filter assumes, sensing.length_noise_std)");
  };
  if (node.has("mocap")) {
    const YamlNode c = node["mocap"];
    c.allowKeys({"noise_std", "rate", "latency", "dropout_probability", "fuse"});
    r.sensors.mocap = true;
    if (c.has("noise_std")) r.sensors.mocapNoiseStd = c["noise_std"].asNonNegative();
    if (c.has("rate")) r.sensors.mocapRate = c["rate"].asPositive();
    if (c.has("latency")) r.sensors.mocapLatency = c["latency"].asNonNegative();
    if (c.has("dropout_probability")) {
      r.sensors.mocapDropout = c["dropout_probability"].asNonNegative();
      if (r.sensors.mocapDropout >= 1.0) c["dropout_probability"].fail("dropout_probability must lie in [0, 1)");
    }
    // Fused by the filter when it runs (a calibration experiment with the finite difference logs it only).
    const bool fuse = c.has("fuse") ? c["fuse"].asBool() : kalman;
    if (fuse && !kalman) needsKalman(c["fuse"], "mocap");
    arm.mocap = fuse;
    arm.mocapStd = r.sensors.mocapNoiseStd;
  }
  if (node.has("joint_encoders")) {
    const YamlNode e = node["joint_encoders"];
    e.allowKeys({"joints", "noise_std", "resolution", "fuse"});
    const bool fuse = !e.has("fuse") || e["fuse"].asBool();
    if (fuse) needsKalman(e, "joint_encoders");
    // joints: all (every passive dof), or link names (every dof of that link's joint) or
    // "<link>_<i>" (its i-th dof, 1-based), as the transports name active joints.
    std::vector<int>& dofs = r.sensors.jointEncoderDofs;
    const YamlNode j = e["joints"];
    if (j.isScalar()) {
      if (j.asString() != "all") j.fail("joints: expected all or a list of joint (link) names");
      dofs = model.passiveDofs;
    } else {
      for (size_t i = 0; i < j.size(); ++i) {
        const std::string name = j.at(i).asString();
        bool found = false;
        for (int k = 0; k < model.numLinks() && !found; ++k) {
          const int first = model.linkFirstDof[k], count = model.linkNumDofs[k];
          if (name == model.links[k].name) {
            for (int d = 0; d < count; ++d) dofs.push_back(first + d);
            found = true;
          }
          for (int d = 0; d < count && !found; ++d)
            if (name == model.links[k].name + "_" + std::to_string(d + 1)) {
              dofs.push_back(first + d);
              found = true;
            }
        }
        if (!found) j.at(i).fail("joints: no link (joint) named '" + name + "' in the model");
      }
    }
    for (size_t a = 0; a < dofs.size(); ++a)
      for (size_t b = 0; b < a; ++b)
        if (dofs[a] == dofs[b]) j.fail("joints: a dof is named twice");
    if (e.has("noise_std")) r.sensors.jointEncoderNoiseStd = e["noise_std"].asNonNegative();
    if (e.has("resolution")) r.sensors.jointEncoderResolution = e["resolution"].asPositive();
    if (fuse) arm.jointDofs = dofs;
    // Quantisation adds a uniform error of variance resolution^2 / 12.
    const double res = r.sensors.jointEncoderResolution;
    arm.jointStd = std::sqrt(r.sensors.jointEncoderNoiseStd * r.sensors.jointEncoderNoiseStd + res * res / 12.0);
  }
  if (node.has("imu")) {
    const YamlNode u = node["imu"];
    u.allowKeys({"link", "rate", "gyro_noise_std", "gyro_bias_walk", "fuse"});
    const bool fuse = !u.has("fuse") || u["fuse"].asBool();
    if (fuse) needsKalman(u, "imu");
    const std::string link = u["link"].asString();
    for (int k = 0; k < model.numLinks(); ++k)
      if (model.links[k].name == link) r.sensors.imuLink = k;
    if (r.sensors.imuLink < 0) u["link"].fail("link: no link named '" + link + "' in the model");
    if (u.has("rate")) r.sensors.imuRate = u["rate"].asPositive();
    if (u.has("gyro_noise_std")) r.sensors.gyroNoiseStd = u["gyro_noise_std"].asNonNegative();
    if (u.has("gyro_bias_walk")) r.sensors.gyroBiasWalk = u["gyro_bias_walk"].asNonNegative();
    if (fuse) arm.imuLink = r.sensors.imuLink;
    arm.gyroStd = r.sensors.gyroNoiseStd;
  }
  if (node.has("latency")) {
    const YamlNode l = node["latency"];
    l.allowKeys({"feedback", "command"});
    if (l.has("feedback")) r.feedbackLatency = l["feedback"].asNonNegative();
    if (l.has("command")) r.commandLatency = l["command"].asNonNegative();
  }
  if (r.friction.side == FrictionSide::Drum && !r.winch.drive.enabled)
    node["friction"]["side"].fail("side: drum needs winch.drive (a first-order winch does not feel the load on its drum)");
  // Friction, winch dynamics and load cells act through the cables' tensions: they need elastic
  // cables (an ideal, inextensible cable has no tension of its own in length mode).
  if (!r.elastic()) {
    for (const char* key : {"friction", "winch", "load_cells"})
      if (node.has(key) && !(std::string(key) == "load_cells" && ex.plant.mode == ActuationMode::Force))
        node[key].fail(std::string(key) + " acts through the cables' tensions: give cables.stiffness (elastic "
                       "cables between winch and attachment)");
    // Length mode on ideal cables: the arm goes where the lengths put it, so its inertia changes
    // nothing (only the attachment offsets move it); force mode drives the plant's own dynamics.
    if (ex.plant.mode == ActuationMode::Length && node.has("mismatch"))
      for (const char* key : {"mass_scale", "inertia_scale", "com_offset"})
        if (node["mismatch"].has(key))
          node["mismatch"][key].fail(std::string(key) + " has no effect on this robot: in length mode on ideal cables "
                                     "the arm goes where the cable lengths put it, whatever its inertia; give "
                                     "cables.stiffness (elastic cables), or use plant mode force");
  } else {
    if (ex.plant.mode != ActuationMode::Length)
      node["cables"].fail("elastic cables model length-controlled winches: use plant mode length");
    if (model.p > 0) node["cables"].fail("elastic cables are modelled for robots without active joints (an MCDR)");
  }
}

void readOnline(const YamlNode& node, const Model& model, Experiment& ex) {
  node.allowKeys({"max_feedback_age_periods", "startup_timeout", "length_min", "length_max", "joint_margin",
                  "max_cable_speed", "clock_drift", "max_clock_jump", "frozen_sensor_time", "frozen_sensor_motion",
                  "arm_max_age"});
  WatchdogSettings& w = ex.watchdog;
  if (node.has("max_feedback_age_periods")) w.maxAgePeriods = node["max_feedback_age_periods"].asPositive();
  if (node.has("startup_timeout")) w.startupTimeout = node["startup_timeout"].asPositive();
  if (node.has("length_min")) w.lengthMin = node["length_min"].isScalar()
                                               ? VecX::Constant(model.m, node["length_min"].asNonNegative())
                                               : node["length_min"].asVector(model.m);
  if (node.has("length_max")) w.lengthMax = node["length_max"].isScalar()
                                               ? VecX::Constant(model.m, node["length_max"].asPositive())
                                               : node["length_max"].asVector(model.m);
  if (node.has("joint_margin")) w.jointMargin = node["joint_margin"].asNonNegative();
  if (node.has("max_cable_speed")) w.maxCableSpeed = node["max_cable_speed"].asPositive();
  if (node.has("clock_drift")) w.clockDrift = node["clock_drift"].asNonNegative();
  if (node.has("max_clock_jump")) w.maxClockJump = node["max_clock_jump"].asPositive();
  if (node.has("frozen_sensor_time")) w.frozenSensorTime = node["frozen_sensor_time"].asNonNegative();
  if (node.has("frozen_sensor_motion")) w.frozenSensorMotion = node["frozen_sensor_motion"].asPositive();
  if (node.has("arm_max_age")) w.armMaxAge = node["arm_max_age"].asPositive();
}

}  // namespace trispace::io
