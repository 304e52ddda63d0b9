// Experiment files with mistakes: every kind of error names the file, the exact line and the key
// path (file:line:column: key: message); an error a --set override causes starts with
// "--set <expr>:"; a valid --set changes the parsed Experiment; and `trispace simulate` on a bad
// file exits with code 2 and prints the message on stderr. Format: docs/experiment-format.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "io_test_util.hpp"
#include "trispace/io/experiment_io.hpp"
#include "trispace/trajectory/shapes.hpp"

namespace trispace {
namespace {

namespace fs = std::filesystem;

// A small experiment that reads without error; every case below changes one thing in it.
const char* kGood = R"(# A minimal experiment (tests/io/test_experiment_errors.cpp)
name: minimal
model: ../models/bmarm.yaml
seed: 3
initial_state:
  q: [0.18, 0, 0, -0.45]
trajectory:
  type: star
  centre: [0, 0.5953, 0]
  normal: [0, -1, 0]
  radius: 0.05
  duration: 5
control:
  frequency: 100
  kp: 200
  kd: 28
  alpha: 1.0e-6
  beta: 0.01
  interference:
    links: [lower_arm]
    cables: [cable1, cable2]
plant:
  mode: length
  substeps: 5
sensing:
  length_noise_std: 1.0e-5
failure:
  max_error: 0.1
learning:
  method: pattern_search
  iterations: 3
)";

const char* kSource = "exp.yaml";

// The shipped experiments' directory: the good file's relative model path starts there.
std::string baseDir() { return std::string(TRISPACE_SOURCE_DIR) + "/experiments"; }

// The good experiment with the first occurrence of `from` replaced by `to`; `line` is the 1-based
// line where the replacement starts.
std::string mutate(const std::string& text, const std::string& from, const std::string& to, int& line) {
  std::string out = text;
  const size_t at = out.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture does not contain: " << from;
  if (at == std::string::npos) return out;
  line = 1 + static_cast<int>(std::count(out.begin(), out.begin() + static_cast<long>(at), '\n'));
  out.replace(at, from.size(), to);
  return out;
}

std::string escapeRegex(const std::string& s) {
  static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
  return std::regex_replace(s, special, R"(\$&)");
}

// The message of the ConfigError parsing `text` throws ("" and a failure if it throws none).
std::string parseError(const std::string& text, const std::vector<std::string>& overrides = {},
                       const std::string& base = baseDir()) {
  try {
    parseExperiment(text, kSource, base, overrides);
  } catch (const ConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ConfigError: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

// `what` is "exp.yaml:<line>:<column>: <key>: ..." and contains `fragment`.
void expectLocated(const std::string& what, int line, const std::string& key, const std::string& fragment) {
  const std::regex located("^" + escapeRegex(kSource) + ":" + std::to_string(line) + ":[0-9]+: " +
                           (key.empty() ? std::string() : escapeRegex(key) + ": "));
  EXPECT_TRUE(std::regex_search(what, located)) << "expected " << kSource << ":" << line << ":<column>: " << key
                                                << ": ..., got: " << what;
  EXPECT_NE(what.find(fragment), std::string::npos) << "expected '" << fragment << "' in: " << what;
}

TEST(ExperimentErrors, GoodFixtureReads) {
  const Experiment ex = parseExperiment(kGood, kSource, baseDir());
  EXPECT_EQ(ex.name, "minimal");
  EXPECT_EQ(ex.model->n, 4);
  EXPECT_EQ(ex.seed, 3u);
  EXPECT_EQ(ex.controller.kp, VecX::Constant(3, 200.0));
  EXPECT_EQ(ex.controller.interference.pairs.size(), 2u);
  EXPECT_TRUE(ex.hasLearning);
  EXPECT_EQ(ex.learning.iterations, 3);
}

struct BadCase {
  const char* name;
  const char* from;
  const char* to;
  const char* key;       // the key path the message must name ("" for a YAML syntax error)
  const char* fragment;  // a piece of the explanation
  int lineOffset = 0;    // the error is on this many lines below the replaced text
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadExperiment : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadExperiment, NamesFileLineAndKey) {
  const BadCase& c = GetParam();
  int line = 0;
  const std::string text = mutate(kGood, c.from, c.to, line);
  expectLocated(parseError(text), line + c.lineOffset, c.key, c.fragment);
}

INSTANTIATE_TEST_SUITE_P(
    ExperimentFiles, BadExperiment,
    ::testing::Values(
        // Unknown keys, at every level.
        BadCase{"UnknownTopLevelKey", "failure:", "falure:", "falure", "unknown key 'falure' (expected one of: name,"},
        BadCase{"UnknownControlKey", "kd: 28", "kdd: 28", "control.kdd", "unknown key 'kdd'"},
        BadCase{"UnknownInterferenceKey", "links: [lower_arm]", "link: [lower_arm]", "control.interference.link",
                "unknown key 'link'"},
        BadCase{"UnknownPlantKey", "mode: length", "mdoe: length", "plant.mdoe", "unknown key 'mdoe'"},
        BadCase{"UnknownSensingKey", "length_noise_std:", "length_noise:", "sensing.length_noise",
                "unknown key 'length_noise'"},
        BadCase{"UnknownTrajectoryKey", "radius: 0.05", "radiuss: 0.05", "trajectory.radiuss",
                "unknown key 'radiuss' for a star trajectory"},
        BadCase{"TrajectoryKeyOfAnotherType", "  radius: 0.05\n", "  radius: 0.05\n  turns: 3\n", "trajectory.turns",
                "unknown key 'turns' for a star trajectory", 1},
        BadCase{"KeyGivenTwice", "  kd: 28\n", "  kd: 28\n  kd: 30\n", "control.kd", "key 'kd' given twice (first on line", 1},
        // Wrong types.
        BadCase{"TextForANumber", "kp: 200", "kp: fast", "control.kp", "expected a number, got 'fast'"},
        BadCase{"ListForAScalar", "max_error: 0.1", "max_error: [0.1]", "failure.max_error", "expected a number, got a list"},
        BadCase{"NotABoolean", "length_noise_std: 1.0e-5", "perfect: maybe", "sensing.perfect",
                "expected true or false, got 'maybe'"},
        // Bad values.
        BadCase{"NegativeGain", "kd: 28", "kd: -28", "control.kd", "expected a positive number, got '-28'"},
        BadCase{"ZeroGain", "kp: 200", "kp: 0", "control.kp", "expected a positive number, got '0'"},
        BadCase{"ZeroGainInAList", "kp: 200", "kp: [200, 0, 200]", "control.kp", "every value must be positive"},
        BadCase{"GainListOfTheWrongLength", "kp: 200", "kp: [200, 200]", "control.kp", "expected a list of 3 numbers, got 2"},
        BadCase{"InitialStateOfTheWrongLength", "q: [0.18, 0, 0, -0.45]", "q: [0.18, 0, 0]", "initial_state.q",
                "expected a list of 4 numbers, got 3"},
        BadCase{"ZeroCount", "max_error: 0.1", "max_qp_failures: 0", "failure.max_qp_failures",
                "expected an integer >= 1, got 0"},
        BadCase{"NegativeSeed", "seed: 3", "seed: -3", "seed", "expected an integer >= 0, got -3"},
        // Names that are not among the choices.
        BadCase{"UnknownTrajectoryType", "type: star", "type: hexagon", "trajectory.type",
                "unknown trajectory type 'hexagon' (expected spline, bmarm_star"},
        BadCase{"UnknownPlantMode", "mode: length", "mode: velocity", "plant.mode",
                "unknown plant mode 'velocity' (expected length or force)"},
        BadCase{"UnknownLearningMethod", "method: pattern_search", "method: genetic", "learning.method",
                "unknown learning method 'genetic' (expected pattern_search or pso)"},
        BadCase{"UnknownModelFormat", "seed: 3", "model_format: urdf", "model_format", "unknown model format 'urdf'"},
        BadCase{"InterferenceWithUnknownLink", "links: [lower_arm]", "links: [lower_arm, forearm]",
                "control.interference.links[1]", "'forearm' is not a link of the model"},
        BadCase{"InterferenceWithUnknownCable", "cables: [cable1, cable2]", "cables: [cable1, cable9]",
                "control.interference.cables[1]", "'cable9' is not a cable of the model"},
        // What only several keys together can tell.
        BadCase{"ShapeAxesGivenTwoWays", "  normal: [0, -1, 0]\n", "  normal: [0, -1, 0]\n  u: [1, 0, 0]\n",
                "trajectory", "give the shape's axes one way", -2},
        BadCase{"ThetaBoxUpsideDown", "  iterations: 3\n", "  iterations: 3\n  theta_min: 1\n  theta_max: -1\n",
                "learning.theta_min", "theta_min[0] is above theta_max[0]", 1},
        // Reference learning (learning.reference): each bad value named with its key.
        BadCase{"ReferenceLearningGainTooLarge", "  iterations: 3\n", "  iterations: 3\n  reference: {gain: 3}\n",
                "learning.reference.gain", "must be in [0, 2]", 1},
        BadCase{"ReferenceLearningGainPerRowWrongSize", "  iterations: 3\n",
                "  iterations: 3\n  reference: {gain: [0.5, 0.5]}\n", "learning.reference.gain", "3", 1},
        BadCase{"ReferenceLearningWithoutGain", "  iterations: 3\n", "  iterations: 3\n  reference: {lead: 2}\n",
                "learning.reference", "needs a gain", 1},
        BadCase{"ReferenceLearningFractionalLead", "  iterations: 3\n",
                "  iterations: 3\n  reference: {gain: 0.5, lead: 1.5}\n", "learning.reference.lead",
                "whole number of samples", 1},
        BadCase{"ReferenceLearningCutoffAboveNyquist", "  iterations: 3\n",
                "  iterations: 3\n  reference: {gain: 0.5, q_cutoff_hz: 60}\n", "learning.reference.q_cutoff_hz",
                "below half the control rate", 1},
        BadCase{"ReferenceLearningUnknownKey", "  iterations: 3\n", "  iterations: 3\n  reference: {gain: 0.5, gian: 1}\n",
                "learning.reference.gian", "unknown key 'gian'", 1},
        BadCase{"ReferenceLearningUnknownErrorSource", "  iterations: 3\n",
                "  iterations: 3\n  reference: {gain: 0.5, error: truth}\n", "learning.reference.error",
                "unknown error source 'truth' (expected estimate or mocap)", 1},
        BadCase{"ReferenceLearningMocapWithoutAMocap", "  iterations: 3\n",
                "  iterations: 3\n  reference: {gain: 0.5, error: mocap}\n", "learning.reference.error",
                "needs a motion capture on the robot", 1},
        // Not YAML at all.
        BadCase{"YamlSyntaxError", "kd: 28", "kd: 28: 3", "", "YAML syntax error: illegal map value"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST(ExperimentErrors, TrajectoryKeyItsTypeDoesNotRead) {
  // A duration on the BMArm star (fixed data) would otherwise be ignored without a word.
  int line = 0;
  const std::string text = mutate(kGood, "  type: star\n  centre: [0, 0.5953, 0]\n  normal: [0, -1, 0]\n"
                                  "  radius: 0.05\n  duration: 5\n",
                                  "  type: bmarm_star\n  duration: 5\n", line);
  expectLocated(parseError(text), line + 1, "trajectory.duration",
                "unknown key 'duration' for a bmarm_star trajectory (expected one of: type, repeat,");
}

// --- The model and other files an experiment points to ------------------------------------------

TEST(ExperimentErrors, MissingModelFileNamesTheExperimentLineAndTheModelPath) {
  int line = 0;
  const std::string text = mutate(kGood, "model: ../models/bmarm.yaml", "model: ../models/nothere.yaml", line);
  const std::string what = parseError(text);
  expectLocated(what, line, "model", "cannot load the model: ");
  // The path as resolved from the experiment's directory.
  const std::string resolved = (fs::path(baseDir()) / "../models/nothere.yaml").lexically_normal().string();
  EXPECT_NE(what.find(resolved + ": no such file or directory"), std::string::npos) << what;
}

TEST(ExperimentErrors, ModelFileErrorCarriesTheModelFilesOwnLocation) {
  struct ModelCase {
    const char *from, *to, *key, *fragment;
    int lineOffset;
  };
  const ModelCase cases[] = {
      {"mass: 0.1313765", "mass: -0.1313765", "links[1].mass", "expected a positive number, got '-0.1313765'", 0},
      {"    mass: 0.1313765\n", "    mass: 0.1313765\n    mass: 0.2\n", "links[1].mass",
       "key 'mass' given twice (first on line", 1},
      {"type: position", "type: orientation", "operational_spaces[0].axes",
       "an orientation space has no axes", 3},
  };
  const std::string dir = test::scratchDir("experiment_bad_model");
  const std::string good = test::readFile(std::string(TRISPACE_SOURCE_DIR) + "/models/bmarm.yaml");
  int line = 0;
  const std::string text = mutate(kGood, "model: ../models/bmarm.yaml", "model: broken.yaml", line);
  for (const ModelCase& c : cases) {
    int modelLine = 0;
    test::writeFile(dir + "/broken.yaml", mutate(good, c.from, c.to, modelLine));
    const std::string what = parseError(text, {}, dir);
    expectLocated(what, line, "model", "cannot load the model: ");
    const std::regex modelLocation(escapeRegex(dir + "/broken.yaml") + ":" + std::to_string(modelLine + c.lineOffset) +
                                   ":[0-9]+: " + escapeRegex(c.key) + ": " + escapeRegex(c.fragment));
    EXPECT_TRUE(std::regex_search(what, modelLocation)) << c.key << ": " << what;
  }
}

// A model may have zero principal moments; a run needs M positive definite at its initial state.
// The BMArm's forearm as a point mass on its elbow axis: the elbow (q4) moves no inertia.
TEST(ExperimentErrors, SingularMassMatrixAtTheInitialStateNamesTheJointDirection) {
  const std::string dir = test::scratchDir("experiment_singular_mass");
  std::string model = test::readFile(std::string(TRISPACE_SOURCE_DIR) + "/models/bmarm.yaml");
  int modelLine = 0;
  model = mutate(model,
                 "    com: [1.56661e-07, 0.0801433, -1.28202e-07]\n"
                 "    inertia: {xx: 4.9116366e-04, yy: 1.9877175e-05, zz: 4.9029819e-04, xy: 0, xz: 6.5012847e-07",
                 "    com: [0, 0, 0]\n    inertia: {xx: 0, yy: 1.9877175e-05, zz: 4.9029819e-04, xy: 0, xz: 0", modelLine);
  test::writeFile(dir + "/point_forearm.yaml", model);
  int line = 0;
  const std::string text = mutate(kGood, "model: ../models/bmarm.yaml", "model: point_forearm.yaml", line);
  // The initial_state mapping starts on the line after its key.
  const int stateLine =
      2 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(text.find("initial_state:")), '\n'));
  const std::string what = parseError(text, {}, dir);
  expectLocated(what, stateLine, "initial_state", "the mass matrix is singular at q = [0.18, 0, 0, -0.45]");
  EXPECT_NE(what.find("[link 'lower_arm' q4 (R_X rotation about x)]"), std::string::npos) << what;
}

TEST(ExperimentErrors, MissingCasprTrajectoryFileNamesTheExperimentLine) {
  int line = 0;
  const std::string text = mutate(kGood, "  type: star\n  centre: [0, 0.5953, 0]\n  normal: [0, -1, 0]\n"
                                  "  radius: 0.05\n  duration: 5\n",
                                  "  type: caspr\n  file: nothere_trajectories.xml\n  id: star_m\n", line);
  const std::string what = parseError(text);
  expectLocated(what, line + 1, "trajectory.file", "cannot load CASPR trajectory 'star_m': ");
  EXPECT_NE(what.find("nothere_trajectories.xml: cannot open file"), std::string::npos) << what;
}

// --- --set overrides ----------------------------------------------------------------------------

// The message of the error the override `set` causes on the good experiment, checked to start
// with "<file>: --set <set>: " and to contain `fragment`.
void expectOverrideError(const std::string& set, const std::string& fragment) {
  const std::string what = parseError(kGood, {set});
  EXPECT_EQ(what.rfind(std::string(kSource) + ": --set " + set + ": ", 0), 0u) << what;
  EXPECT_NE(what.find(fragment), std::string::npos) << "expected '" << fragment << "' in: " << what;
}

TEST(ExperimentOverrides, UnknownKey) {
  expectOverrideError("control.kpp=5", "unknown key 'kpp' (expected one of: frequency, kp,");
  expectOverrideError("controll.kp=5", "the file has no key 'controll' here");
}

TEST(ExperimentOverrides, PathThroughANonMap) {
  expectOverrideError("control.kp.x=1", "'x' is not inside a mapping");
  expectOverrideError("trajectory.centre.x=1", "'x' is not inside a mapping");
}

TEST(ExperimentOverrides, ListIndexOutOfRangeOrNotAList) {
  expectOverrideError("initial_state.q[4]=0", "'q' has no element 4");
  expectOverrideError("control.kp[0]=1", "'kp' has no element 0");
}

TEST(ExperimentOverrides, ListIndexThatIsNotAnIndex) {
  expectOverrideError("control.kd[-1]=30", "'kd[-1]' is not key[N]");
  expectOverrideError("initial_state.q[1x]=0", "'q[1x]' is not key[N]");
  expectOverrideError("initial_state.q[1]x=0", "'q[1]x' is not key[N]");
}

TEST(ExperimentOverrides, MalformedWithoutEquals) {
  expectOverrideError("control.kp", "expected key.path=value");
  expectOverrideError("=5", "expected key.path=value");
}

TEST(ExperimentOverrides, MalformedValue) { expectOverrideError("control.kp=[1,", "the value is not valid YAML"); }

TEST(ExperimentOverrides, BadValueIsCheckedLikeTheFile) {
  expectOverrideError("control.kp=-1", "expected a positive number, got '-1'");
  expectOverrideError("initial_state.q=[0, 0]", "expected a list of 4 numbers, got 2");
  expectOverrideError("control.interference.links[0]=forearm", "'forearm' is not a link of the model");
}

TEST(ExperimentFile, PerturbationInLengthModeIsAnError) {
  // In length mode the plant follows the commanded lengths; its inertia plays no part.
  const std::string message = parseError(kGood, {"plant.mode=length", "plant.mass_scale=1.2"});
  EXPECT_NE(message.find("mass_scale has no effect in length mode"), std::string::npos) << message;
}

TEST(ExperimentFile, RobotInertiaMismatchOnIdealCablesInLengthModeIsAnError) {
  // The same for the robot behind the seam: on ideal cables in length mode it goes where the
  // lengths put it. With elastic cables, or in force mode, the keys are read.
  for (const char* key : {"mass_scale: 1.2", "inertia_scale: 0.8", "com_offset: [0, 0.005, 0]"}) {
    const std::string robot = std::string("robot:\n  mismatch:\n    ") + key + "\n";
    const std::string message = parseError(kGood + robot, {"plant.mode=length"});
    EXPECT_NE(message.find("has no effect on this robot"), std::string::npos) << key << ": " << message;
    EXPECT_NE(message.find("robot.mismatch."), std::string::npos) << key << ": " << message;
  }
  const std::string heavier = "robot:\n  mismatch:\n    mass_scale: 1.2\n";
  EXPECT_NO_THROW(parseExperiment(kGood + heavier + "  cables:\n    stiffness: 2.0e4\n", kSource, baseDir(),
                                  {"plant.mode=length"}));
  EXPECT_NO_THROW(parseExperiment(kGood + heavier, kSource, baseDir(), {"plant.mode=force"}));
}

TEST(ExperimentFile, PredictionStartIsRead) {
  EXPECT_EQ(parseExperiment(kGood, kSource, baseDir(), {"plant.predict_from=command"}).plant.predictFrom,
            PredictionStart::Command);
  EXPECT_EQ(parseExperiment(kGood, kSource, baseDir(), {"plant.predict_from=estimate"}).plant.predictFrom,
            PredictionStart::Estimate);
  const std::string message = parseError(kGood, {"plant.predict_from=banana"});
  EXPECT_NE(message.find("unknown prediction start 'banana'"), std::string::npos) << message;
}

TEST(ExperimentFile, EstimatorIsReadAndEachKeepsItsOwnKeys) {
  // kGood with more keys in its sensing section.
  auto sensing = [](const std::string& extra) {
    int line = 0;
    return mutate(kGood, "  length_noise_std: 1.0e-5\n", "  length_noise_std: 1.0e-5\n" + extra, line);
  };
  // Noisy lengths (kGood's 1e-5 m): the filter unless named; exact sensors: the finite difference.
  EXPECT_EQ(parseExperiment(kGood, kSource, baseDir()).sensing.estimator, EstimatorType::Kalman);
  EXPECT_EQ(parseExperiment(kGood, kSource, baseDir(), {"sensing.length_noise_std=0"}).sensing.estimator,
            EstimatorType::FiniteDifference);
  EXPECT_EQ(parseExperiment(kGood, kSource, baseDir(), {"sensing.length_noise_std=0", "sensing.encoder_noise_std=1e-4"})
                .sensing.estimator,
            EstimatorType::Kalman);
  EXPECT_EQ(parseExperiment(sensing("  estimator: finite_difference\n  velocity_cutoff_hz: 200\n"), kSource, baseDir())
                .sensing.estimator,
            EstimatorType::FiniteDifference);
  const Experiment adaptive = parseExperiment(
      sensing("  kalman:\n    adaptive: false\n    adaptation_window: 20\n    acceleration_std_min: 0.5\n"
              "    acceleration_std_max: 50\n"),
      kSource, baseDir());
  EXPECT_FALSE(adaptive.sensing.kalman.adaptive);
  EXPECT_EQ(adaptive.sensing.kalman.adaptationWindow, 20.0);
  EXPECT_EQ(adaptive.sensing.kalman.accelerationStdMin, 0.5);
  EXPECT_EQ(adaptive.sensing.kalman.accelerationStdMax, 50.0);
  const Experiment ex =
      parseExperiment(sensing("  estimator: kalman\n  kalman:\n    acceleration_std: 3\n"), kSource, baseDir());
  EXPECT_EQ(ex.sensing.estimator, EstimatorType::Kalman);
  EXPECT_EQ(ex.sensing.kalman.accelerationStd, 3.0);
  std::string message = parseError(sensing("  estimator: ukf\n"));
  EXPECT_NE(message.find("unknown estimator 'ukf' (expected finite_difference or kalman)"), std::string::npos) << message;
  message = parseError(sensing("  estimator: finite_difference\n  kalman:\n    acceleration_std: 3\n"));
  EXPECT_NE(message.find("the kalman section has no effect with estimator: finite_difference"), std::string::npos)
      << message;
  EXPECT_NE(message.find("sensing.kalman"), std::string::npos) << message;
  message = parseError(sensing("  estimator: kalman\n  velocity_cutoff_hz: 200\n"));
  EXPECT_NE(message.find("velocity_cutoff_hz has no effect with estimator: kalman"), std::string::npos) << message;
  message = parseError(sensing("  velocity_cutoff_hz: 200\n"));  // the filter by default with noise
  EXPECT_NE(message.find("set estimator: finite_difference"), std::string::npos) << message;
  message = parseError(sensing("  kalman:\n    acceleration_std_min: 5\n    acceleration_std_max: 2\n"));
  EXPECT_NE(message.find("acceleration_std_min must not exceed acceleration_std_max"), std::string::npos) << message;
  message = parseError(sensing("  estimator: kalman\n  kalman:\n    acceleration_std: 0\n"));
  EXPECT_NE(message.find("expected a positive number"), std::string::npos) << message;
  message = parseError(sensing("  estimator: kalman\n  kalman:\n    accel_std: 1\n"));
  EXPECT_NE(message.find("unknown key 'accel_std'"), std::string::npos) << message;
}

TEST(ExperimentOverrides, ErrorOutsideTheOverriddenPathKeepsItsFileLocation) {
  // A typo 'kpx' in the file is not blamed on --set control.kp (a key that merely starts alike).
  int line = 0;
  const std::string text = mutate(kGood, "  kd: 28\n", "  kpx: 28\n", line);
  expectLocated(parseError(text, {"control.kp=150"}), line, "control.kpx", "unknown key 'kpx'");
}

TEST(ExperimentOverrides, ValidSetChangesTheValue) {
  const Experiment ex = parseExperiment(kGood, kSource, baseDir(),
                                        {"control.kp=150", "control.kd=[20, 21, 22]", "initial_state.q[1]=0.2",
                                         "trajectory.radius=0.04", "plant.mode=force", "plant.random_relative=0.1",
                                         "control.joint_limits={k1: 5}", "learning.method=pso", "seed=7"});
  EXPECT_EQ(ex.controller.kp, VecX::Constant(3, 150.0));
  EXPECT_EQ(ex.controller.kd, (VecX(3) << 20, 21, 22).finished());
  EXPECT_EQ(ex.run.q0, (VecX(4) << 0.18, 0.2, 0, -0.45).finished());
  const auto* star = dynamic_cast<const Star*>(ex.trajectory.get());
  ASSERT_NE(star, nullptr);
  EXPECT_EQ(star->params().radius, 0.04);
  EXPECT_EQ(ex.plant.randomRelative, 0.1);  // a key the file does not have
  EXPECT_TRUE(ex.controller.jointLimits.common.enabled);
  EXPECT_EQ(ex.controller.jointLimits.common.k1, 5.0);
  EXPECT_EQ(ex.learning.method, LearningSettings::Method::ParticleSwarm);
  EXPECT_EQ(ex.seed, 7u);
  // Untouched values stay the file's.
  EXPECT_EQ(ex.controller.interference.pairs.size(), 2u);
  EXPECT_EQ(ex.plant.substeps, 5);
}

// --- The CLI ------------------------------------------------------------------------------------

TEST(ExperimentCli, SimulateOnABadFileExitsWithCode2AndPrintsTheMessage) {
  const std::string dir = test::scratchDir("experiment_cli_bad");
  int line = 0;
  std::string text = mutate(kGood, "kd: 28", "kd: -28", line);
  int modelLine = 0;
  text = mutate(text, "model: ../models/bmarm.yaml",
                "model: " + std::string(TRISPACE_SOURCE_DIR) + "/models/bmarm.yaml", modelLine);
  const std::string path = dir + "/bad.yaml";
  test::writeFile(path, text);
  const test::CliResult r = test::runCli({"simulate", path, "-q", "-o", dir + "/out"}, dir);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("trispace: " + path + ":" + std::to_string(line) + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(": control.kd: expected a positive number, got '-28'"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(dir + "/out"));

  // A bad --set on a good file: the same exit code, the override named.
  test::writeFile(path, mutate(kGood, "model: ../models/bmarm.yaml",
                               "model: " + std::string(TRISPACE_SOURCE_DIR) + "/models/bmarm.yaml", modelLine));
  const test::CliResult s = test::runCli({"simulate", path, "-q", "-o", dir + "/out", "--set", "control.kpp=5"}, dir);
  EXPECT_EQ(s.exitCode, 2) << s.err;
  EXPECT_EQ(s.err.rfind("trispace: " + path + ": --set control.kpp=5: unknown key 'kpp'", 0), 0u) << s.err;
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

}  // namespace
}  // namespace trispace

namespace trispace {
namespace {

// control.type and control.computed_torque (docs/experiment-format.md): read into the settings,
// default the tri-space controller, and unknown names say what is expected.
TEST(ExperimentOverrides, ControllerTypeAndBaselineSettings) {
  EXPECT_EQ(parseExperiment(kGood, kSource, baseDir()).controller.type, ControllerType::TriSpace);
  const Experiment ex =
      parseExperiment(kGood, kSource, baseDir(),
                      {"control.type=computed_torque_joint",
                       "control.computed_torque={distribution: puncture, joint_kp: 100, null_space: {kd: 3}}"});
  EXPECT_EQ(ex.controller.type, ControllerType::ComputedTorqueJoint);
  EXPECT_EQ(ex.controller.computedTorque.distribution, DistributionMethod::Puncture);
  EXPECT_EQ(ex.controller.computedTorque.jointKp, VecX::Constant(4, 100.0));
  EXPECT_EQ(ex.controller.computedTorque.nullSpaceKd, 3.0);
  EXPECT_EQ(ex.controller.computedTorque.nullSpaceKp, 10.0);
  expectOverrideError("control.type=pid", "unknown controller type 'pid' (expected tri_space, computed_torque_joint");
  expectOverrideError("control.computed_torque={distribution: min_3_norm}", "unknown tension distribution 'min_3_norm'");
  expectOverrideError("control.computed_torque={joint_kp: [1, 2]}", "expected a list of 4 numbers");
}

// The arm's sensors (docs/experiment-format.md, robot.joint_encoders, mocap, imu): read into the
// robot's settings and the filter's (sensing.arm, with quantisation in R), and refused where the
// finite difference would ignore them or a name is unknown.
TEST(ExperimentOverrides, ArmSensorsAreReadAndChecked) {
  const Experiment ex = parseExperiment(
      kGood, kSource, baseDir(),
      {"robot={joint_encoders: {joints: [lower_arm], noise_std: 1.0e-4, resolution: 1.0e-3}, mocap: {noise_std: 2.0e-4, "
       "rate: 50, latency: 0.01, dropout_probability: 0.1}, imu: {link: upper_arm, rate: 200, gyro_noise_std: 0.01}}"});
  const RobotSensors& r = ex.robot.sensors;
  EXPECT_EQ(r.jointEncoderDofs, (std::vector<int>{3}));  // lower_arm: one dof (upper_arm has 0-2)
  EXPECT_EQ(ex.sensing.arm.jointDofs, r.jointEncoderDofs);
  EXPECT_NEAR(ex.sensing.arm.jointStd, std::sqrt(1e-8 + 1e-6 / 12.0), 1e-15);
  EXPECT_TRUE(r.mocap && ex.sensing.arm.mocap);
  EXPECT_EQ(r.mocapRate, 50.0);
  EXPECT_EQ(r.mocapLatency, 0.01);
  EXPECT_EQ(r.mocapDropout, 0.1);
  EXPECT_EQ(ex.sensing.arm.mocapStd, 2e-4);
  EXPECT_EQ(r.imuLink, 0);
  EXPECT_EQ(ex.sensing.arm.imuLink, 0);
  EXPECT_EQ(r.imuRate, 200.0);
  const Experiment unfused = parseExperiment(kGood, kSource, baseDir(),
                                             {"robot={joint_encoders: {joints: all, fuse: false}, mocap: {fuse: false}}"});
  EXPECT_EQ(unfused.robot.sensors.jointEncoderDofs.size(), 4u);
  EXPECT_FALSE(unfused.sensing.arm.any());
  auto refused = [](const std::vector<std::string>& set, const std::string& fragment) {
    const std::string what = parseError(kGood, set);
    EXPECT_NE(what.find(fragment), std::string::npos) << "expected '" << fragment << "' in: " << what;
  };
  refused({"sensing.length_noise_std=0", "robot={joint_encoders: {joints: all}}"}, "fused by the Kalman filter");
  refused({"sensing.length_noise_std=0", "robot={mocap: {fuse: true}}"}, "fused by the Kalman filter");
  refused({"robot={joint_encoders: {joints: [elbow]}}"}, "no link (joint) named 'elbow'");
  refused({"robot={imu: {link: hand}}"}, "no link named 'hand'");
  refused({"robot={mocap: {dropout_probability: 1}}"}, "dropout_probability must lie in [0, 1)");
  refused({"online={arm_max_age: 0}"}, "arm_max_age");
}

}  // namespace
}  // namespace trispace
