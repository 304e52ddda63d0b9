#include "trispace/control/avoidance.hpp"

#include <cmath>
#include <limits>

#include "trispace/kinematics/kinematics.hpp"

namespace trispace {

AvoidanceTerm::AvoidanceTerm(const Model& model, AvoidanceCommon common) : common_(common) {
  state_.gradient = VecX::Zero(model.n);
}

// ---------------------------------------------------------------------------------------------
ManipulabilityTerm::ManipulabilityTerm(const Model& model, const ManipulabilitySettings& settings)
    : AvoidanceTerm(model, settings.common), settings_(settings), measure_(model, true) {}

void ManipulabilityTerm::evaluate(const Model& model, const Data& data) noexcept {
  state_.h = measure_.evaluate(model, data, true);
  state_.gradient = measure_.gradient();
  state_.weight = settings_.weight;
  state_.hardActive = common_.hard && state_.h <= settings_.hardMin + settings_.hardMargin;
}

// ---------------------------------------------------------------------------------------------
namespace {

int segmentCount(const Model& model, const SegmentOwner& owner) {
  if (owner.kind == SegmentOwner::Kind::Link) return 1;
  return static_cast<int>(model.cables[owner.index].attachments.size()) - 1;
}

// The endpoints of segment `s` of an owner, world frame.
void segmentEnds(const Model& model, const Data& data, const SegmentOwner& owner, int s, Vec3& a, Vec3& b) {
  if (owner.kind == SegmentOwner::Kind::Link) {
    const int k = owner.index - 1;
    a = data.o[k];
    b = data.o[k] + data.R[k] * model.links[k].end;
  } else {
    const int first = data.cableFirstAttachment[owner.index];
    a = data.attachmentWorld[first + s];
    b = data.attachmentWorld[first + s + 1];
  }
}

}  // namespace

InterferenceTerm::InterferenceTerm(const Model& model, const InterferenceSettings& settings)
    : AvoidanceTerm(model, settings.common),
      settings_(settings),
      pairDistance_(VecX::Zero(static_cast<Eigen::Index>(settings.pairs.size()))),
      jacA_(MatX::Zero(3, model.n)),
      jacB_(MatX::Zero(3, model.n)),
      scratch_(MatX::Zero(3, model.n)) {}

InterferenceTerm::Closest InterferenceTerm::closest(const Model& model, const Data& data, const SegmentOwner& a,
                                                    const SegmentOwner& b) const noexcept {
  Closest best;
  best.d.distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < segmentCount(model, a); ++i) {
    Vec3 a0, a1;
    segmentEnds(model, data, a, i, a0, a1);
    for (int j = 0; j < segmentCount(model, b); ++j) {
      Vec3 b0, b1;
      segmentEnds(model, data, b, j, b0, b1);
      const SegmentDistance d = segmentDistance(a0, a1, b0, b1);
      if (d.distance < best.d.distance) {
        best.d = d;
        best.segFirst = i;
        best.segSecond = j;
      }
    }
  }
  return best;
}

void InterferenceTerm::pointOnOwnerJacobian(const Model& model, const Data& data, const SegmentOwner& owner,
                                            int segment, double param, const Vec3& point,
                                            Eigen::Ref<MatX> out) noexcept {
  if (owner.kind == SegmentOwner::Kind::Link) {
    pointJacobian(model, data, owner.index, point, out);
    return;
  }
  // A point sliding with the cable segment: the interpolation of its two attachment points.
  const auto& points = model.cables[owner.index].attachments;
  const int first = data.cableFirstAttachment[owner.index];
  pointJacobian(model, data, points[segment].link, data.attachmentWorld[first + segment], out);
  out *= (1.0 - param);
  pointJacobian(model, data, points[segment + 1].link, data.attachmentWorld[first + segment + 1], scratch_);
  out += param * scratch_;
}

void InterferenceTerm::evaluate(const Model& model, const Data& data) noexcept {
  state_.gradient.setZero();
  double best = std::numeric_limits<double>::infinity();
  int bestPair = -1;
  Closest bestClosest;
  for (size_t p = 0; p < settings_.pairs.size(); ++p) {
    const Closest c = closest(model, data, settings_.pairs[p].first, settings_.pairs[p].second);
    pairDistance_[static_cast<Eigen::Index>(p)] = c.d.distance;
    if (c.d.distance < best) {
      best = c.d.distance;
      bestPair = static_cast<int>(p);
      bestClosest = c;
    }
  }
  state_.h = best;
  if (bestPair < 0) {
    state_.weight = 0.0;
    state_.hardActive = false;
    return;
  }
  // d delta / dq = n^T (J_first - J_second) at the closest points (envelope theorem).
  if (best > 0.0) {
    const auto& pair = settings_.pairs[bestPair];
    pointOnOwnerJacobian(model, data, pair.first, bestClosest.segFirst, bestClosest.d.s, bestClosest.d.onFirst, jacA_);
    pointOnOwnerJacobian(model, data, pair.second, bestClosest.segSecond, bestClosest.d.t, bestClosest.d.onSecond,
                         jacB_);
    const Vec3 normal = (bestClosest.d.onFirst - bestClosest.d.onSecond) / best;
    jacA_ -= jacB_;
    state_.gradient.noalias() = jacA_.transpose() * normal;
  }
  const double arg = settings_.lambdaW * (best - settings_.buffer);
  state_.weight = arg > 700.0 ? 0.0 : 1.0 / (1.0 + std::exp(arg));
  state_.hardActive = common_.hard && best <= settings_.hardLimit + settings_.hardMargin;
}

// ---------------------------------------------------------------------------------------------
JointLimitTerm::JointLimitTerm(const Model& model, const JointLimitSettings& settings)
    : AvoidanceTerm(model, settings.common), settings_(settings), buffer_(VecX::Zero(model.n)) {
  if (!(settings.bufferFraction >= 0.0 && settings.bufferFraction < 0.5))
    throw ConfigError("controller.joint_limits.buffer_fraction must be in [0, 0.5): the buffers of a joint's two "
                      "limits would overlap");
  for (int i = 0; i < model.n; ++i) {
    const double range = model.qMax[i] - model.qMin[i];
    buffer_[i] = std::isfinite(range) ? settings.bufferFraction * range : 0.0;
  }
}

void JointLimitTerm::evaluate(const Model& model, const Data& data) noexcept {
  state_.h = 0.0;
  state_.gradient.setZero();
  bool inBuffer = false, nearLimit = false;
  for (int i = 0; i < model.n; ++i) {
    const double q = data.q[i];
    // The hard region is measured from the limit itself, whatever the buffer.
    nearLimit = nearLimit || q >= model.qMax[i] - settings_.hardMargin || q <= model.qMin[i] + settings_.hardMargin;
    const double upper = q - (model.qMax[i] - buffer_[i]);
    const double lower = (model.qMin[i] + buffer_[i]) - q;
    if (std::isfinite(model.qMax[i]) && upper > 0.0) {
      state_.h -= 0.5 * upper * upper;
      state_.gradient[i] = -upper;
      inBuffer = true;
    } else if (std::isfinite(model.qMin[i]) && lower > 0.0) {
      state_.h -= 0.5 * lower * lower;
      state_.gradient[i] = lower;
      inBuffer = true;
    }
  }
  state_.weight = inBuffer ? settings_.weight : 0.0;
  state_.hardActive = common_.hard && nearLimit;
}

}  // namespace trispace
