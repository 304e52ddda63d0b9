// JointPairing, the rule the ROS 1 and ROS 2 adapters share: a cable sample goes with the joints of
// its own stamp, held for them until the next cable sample, and only while they keep pace. Driven
// here as an adapter's receive thread drives it, on the FASTKIT model (two driven bases: p = 4).
#include <gtest/gtest.h>

#include <cmath>

#include "support/alloc_counter.hpp"
#include "trispace/io/model_io.hpp"
#include "trispace/online/joint_pairing.hpp"

namespace trispace {
namespace {

constexpr double kTick = 1e-3;   // s: the robot's tick
constexpr double kT0 = 1000.0;   // s: its clock at tick 0

struct Receiver {
  explicit Receiver(const Model& m) : model(m), queue(m, 16), pairing(m), out(m) {}
  const Model& model;
  FeedbackQueue queue;
  JointPairing pairing;
  Feedback out;

  // The joints of tick k: every active joint at k (so a sample says which tick it got).
  void joints(int k, bool named = true) {
    pairing.active().setConstant(k);
    pairing.joints().setConstant(std::nan(""));
    for (int j = 0; j < model.p; ++j) pairing.joints()[model.activeDofs[j]] = k;
    pairing.onJoints(queue, stamp(k), named, 0.0);
  }
  void cables(int k) { cablesStamped(stamp(k)); }
  void cablesStamped(double s) {
    pairing.beforeCables(queue);
    Feedback* slot = queue.claim();
    ASSERT_NE(slot, nullptr);
    slot->lengths.setZero();
    slot->sourceStamp = slot->stamp = s;
    slot->arrival = 0.0;
    pairing.afterCables(queue, *slot);
  }
  static double stamp(int k) { return kT0 + k * kTick; }
  // The next sample handed to the loop: the tick its joints are of (-1: none handed).
  int next() {
    if (!queue.next(out)) return -1;
    return static_cast<int>(out.active[0]);
  }
};

Model fastkit() { return loadModelYaml(std::string(TRISPACE_SOURCE_DIR) + "/models/fastkit_planar.yaml"); }

TEST(JointPairing, JointsBeforeTheirCablesGoAtOnce) {
  const Model model = fastkit();
  Receiver r(model);
  for (int k = 0; k < 5; ++k) {
    r.joints(k);
    r.cables(k);
    EXPECT_EQ(r.next(), k);
    EXPECT_TRUE(r.out.hasJoints);
    EXPECT_TRUE(JointPairing::sameStamp(r.out.activeStamp, r.out.stamp));
    EXPECT_EQ(r.out.joints[model.activeDofs[0]], k);
  }
}

TEST(JointPairing, ACableSampleWaitsForTheJointsOfItsTick) {
  // The joints just behind their cables (DDS and ROS 1 keep no order between topics): each sample
  // is held until they come, and then carries them, not the previous tick's.
  const Model model = fastkit();
  Receiver r(model);
  r.joints(0);
  r.cables(0);
  EXPECT_EQ(r.next(), 0);
  for (int k = 1; k < 6; ++k) {
    r.cables(k);
    EXPECT_EQ(r.next(), -1) << "tick " << k << ": handed before its joints came";
    r.joints(k);
    EXPECT_EQ(r.next(), k);
    EXPECT_TRUE(r.out.hasJoints);
    EXPECT_TRUE(JointPairing::sameStamp(r.out.activeStamp, r.out.stamp));
  }
}

TEST(JointPairing, JointsThatNeverComeReleaseTheSampleAtTheNextCables) {
  const Model model = fastkit();
  Receiver r(model);
  r.joints(0);
  r.cables(0);
  EXPECT_EQ(r.next(), 0);
  r.cables(1);  // held: the joints kept pace so far
  EXPECT_EQ(r.next(), -1);
  r.cables(2);  // tick 1's joints never came: it goes with the newest (tick 0's), no encoders
  EXPECT_EQ(r.next(), 0);
  EXPECT_FALSE(r.out.hasJoints);
  EXPECT_FALSE(JointPairing::sameStamp(r.out.activeStamp, r.out.stamp));
  EXPECT_TRUE(std::isnan(r.out.joints[model.activeDofs[0]]));
  // The joints no longer keep pace: tick 2 is not held, it goes with the newest at once.
  EXPECT_EQ(r.next(), 0);
  EXPECT_FALSE(r.out.hasJoints);
  // Once they keep pace again, samples wait for them again.
  r.joints(2);
  r.joints(3);
  r.cables(3);
  EXPECT_EQ(r.next(), 3);
  r.cables(4);
  EXPECT_EQ(r.next(), -1);
  r.joints(4);
  EXPECT_EQ(r.next(), 4);
}

TEST(JointPairing, JointsAtALowerRateDelayOneSampleEach) {
  // Joints every fifth tick: the sample after each joints message is held one tick (the joints
  // kept pace with the one before), the others not at all; each goes with the newest joints.
  const Model model = fastkit();
  Receiver r(model);
  int held = 0;
  int handed = 0;
  for (int k = 0; k < 12; ++k) {
    if (k % 5 == 0) r.joints(k);
    r.cables(k);
    for (int got; (got = r.next()) >= 0; ++handed) {
      const int tick = static_cast<int>(std::lround((r.out.stamp - kT0) / kTick));
      EXPECT_LE(k - tick, 1) << "tick " << tick << " handed at " << k;
      held += k - tick;
      EXPECT_EQ(got, tick - tick % 5) << "tick " << tick;
    }
  }
  EXPECT_EQ(held, 2);      // ticks 1 and 6, handed a tick late; 11 is still held at the end
  EXPECT_EQ(handed, 11);
}

TEST(JointPairing, UnstampedSamplesTakeTheNewest) {
  const Model model = fastkit();
  Receiver r(model);
  r.joints(3);
  r.cablesStamped(0.0);
  EXPECT_EQ(r.next(), 3);
  EXPECT_TRUE(r.out.hasJoints);
}

TEST(JointPairing, UnnamedJointsAreNotTheArmsEncodersAndHoldNothing) {
  const Model model = fastkit();
  Receiver r(model);
  r.joints(0, false);
  r.cables(0);
  EXPECT_EQ(r.next(), 0);
  EXPECT_FALSE(r.out.hasJoints);
  r.cables(1);  // never held: unnamed joints are not paired (as through ROS 1)
  EXPECT_EQ(r.next(), 0);
}

TEST(JointPairing, AllocatesNothing) {
  const Model model = fastkit();
  Receiver r(model);
  r.joints(0);
  r.cables(0);
  r.next();
  const test::AllocationScope scope;
  for (int k = 1; k < 200; ++k) {
    r.cables(k);
    r.joints(k);
    r.next();
  }
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace trispace
