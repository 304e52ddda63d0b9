#include "trispace/online/watchdog.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trispace {

VecX cableLengthBound(const Model& model) {
  const double inf = std::numeric_limits<double>::infinity();
  // reach[k]: bound of |origin of link k - origin of its parent| over all poses (link 0 = base).
  const int links = model.numLinks();
  std::vector<double> reach(links + 1, 0.0);
  std::vector<int> parent(links + 1, 0), depth(links + 1, 0);
  for (int k = 0; k < links; ++k) {
    const Link& link = model.links[k];
    double travel = 0.0;
    const int first = model.linkFirstDof[k];
    for (int d = 0; d < model.linkNumDofs[k]; ++d) {
      if (model.dofPrimitive[first + d].revolute) continue;
      travel += std::max(std::abs(model.qMin[first + d]), std::abs(model.qMax[first + d]));
    }
    reach[k + 1] = link.joint.location.norm() + travel;
    parent[k + 1] = link.parent;
    depth[k + 1] = depth[link.parent] + 1;
  }
  // |P_a - P_b| <= the reaches from both links up to their lowest common ancestor, plus the
  // points' distances from their own link origins: the triangle inequality along the chains.
  auto segmentBound = [&](const Attachment& a, const Attachment& b) {
    double sum = a.location.norm() + b.location.norm();
    int i = a.link, j = b.link;
    while (i != j) {
      if (depth[i] >= depth[j]) {
        sum += reach[i];
        i = parent[i];
      } else {
        sum += reach[j];
        j = parent[j];
      }
    }
    return sum;
  };
  VecX bound(model.m);
  for (int c = 0; c < model.m; ++c) {
    const auto& att = model.cables[c].attachments;
    double sum = 0.0;
    for (size_t i = 0; i + 1 < att.size(); ++i) sum += segmentBound(att[i], att[i + 1]);
    bound[c] = std::isfinite(sum) ? sum : inf;
  }
  return bound;
}

const char* feedbackVerdictName(FeedbackVerdict verdict) {
  switch (verdict) {
    case FeedbackVerdict::Valid: return "valid";
    case FeedbackVerdict::NonFinite: return "non-finite value";
    case FeedbackVerdict::LengthOutOfRange: return "cable length outside its possible range";
    case FeedbackVerdict::JointOutOfRange: return "active joint outside its range";
    case FeedbackVerdict::StampNotAdvancing: return "stamp not after the last sample's";
    case FeedbackVerdict::SequenceNotAdvancing: return "sequence number not after the last sample's";
    case FeedbackVerdict::ImpossibleJump: return "cable length jumped faster than it can move";
    case FeedbackVerdict::ClockJump: return "the robot's clock jumped ahead";
  }
  return "unknown";
}

Watchdog::Watchdog(const Model& model, const WatchdogSettings& settings)
    : model_(model),
      settings_(settings),
      activeMin_(model.p),
      activeMax_(model.p),
      last_(model),
      changedAt_(model.m + model.p),
      commandAtChange_(model.m + model.p),
      referenceAtChange_(model.r) {
  lengthMin_ = settings.lengthMin.size() == model.m ? settings.lengthMin : VecX::Zero(model.m);
  lengthMax_ = settings.lengthMax.size() == model.m ? settings.lengthMax : cableLengthBound(model);
  for (int j = 0; j < model.p; ++j) {
    const int d = model.activeDofs[j];
    const double span = model.qMax[d] - model.qMin[d];
    const double margin = std::isfinite(span) ? settings.jointMargin * span : 0.0;
    activeMin_[j] = model.qMin[d] - margin;
    activeMax_[j] = model.qMax[d] + margin;
  }
  reset();
}

void Watchdog::reset() noexcept {
  haveLast_ = false;
  offset_ = 0.0;
  changedAt_.setConstant(std::numeric_limits<double>::quiet_NaN());
  commandAtChange_.setConstant(std::numeric_limits<double>::quiet_NaN());
  referenceAtChange_.setConstant(std::numeric_limits<double>::quiet_NaN());
}

FeedbackVerdict Watchdog::check(const Feedback& f) const noexcept {
  if (!f.lengths.allFinite() || !f.active.allFinite() || !std::isfinite(f.stamp) || !std::isfinite(f.arrival))
    return FeedbackVerdict::NonFinite;
  for (int c = 0; c < model_.m; ++c)
    if (!(f.lengths[c] >= lengthMin_[c] && f.lengths[c] <= lengthMax_[c])) return FeedbackVerdict::LengthOutOfRange;
  for (int j = 0; j < model_.p; ++j)
    if (!(f.active[j] >= activeMin_[j] && f.active[j] <= activeMax_[j])) return FeedbackVerdict::JointOutOfRange;
  return FeedbackVerdict::Valid;
}

FeedbackVerdict Watchdog::admit(const Feedback& f) noexcept {
  const FeedbackVerdict content = check(f);
  if (content != FeedbackVerdict::Valid) return content;
  if (haveLast_) {
    if (!(f.stamp > last_.stamp)) return FeedbackVerdict::StampNotAdvancing;
    if (f.sequence != 0 && last_.sequence != 0 && f.sequence <= last_.sequence)
      return FeedbackVerdict::SequenceNotAdvancing;
    // Causality: no sample arrives sooner after it was taken than the quickest one did (the
    // offset, the smallest arrival - stamp seen). Measured against the last sample instead, a
    // sample held up in transit (a system that did not run our receiver for 100 ms) followed by
    // a prompt one would look like a clock that jumped.
    if (offset_ - (f.arrival - f.stamp) > settings_.maxClockJump) return FeedbackVerdict::ClockJump;
    const double reach = settings_.maxCableSpeed * (f.stamp - last_.stamp);
    for (int c = 0; c < model_.m; ++c)
      if (std::abs(f.lengths[c] - last_.lengths[c]) > reach) return FeedbackVerdict::ImpossibleJump;
  }
  const int m = model_.m;
  for (int i = 0; i < m + model_.p; ++i) {
    const bool changed = !haveLast_ || (i < m ? f.lengths[i] != last_.lengths[i] : f.active[i - m] != last_.active[i - m]);
    if (!changed) continue;
    changedAt_[i] = f.arrival;
    commandAtChange_[i] = std::numeric_limits<double>::quiet_NaN();
    anyChangedAt_ = f.arrival;
    referenceAtChange_.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  // The smallest transport delay seen, which may grow only as fast as the clocks can drift apart.
  const double delay = f.arrival - f.stamp;
  offset_ = haveLast_ ? std::min(delay, offset_ + settings_.clockDrift * (f.arrival - last_.arrival)) : delay;
  last_ = f;
  haveLast_ = true;
  return FeedbackVerdict::Valid;
}

double Watchdog::stampAge(Seconds now) const noexcept {
  return haveLast_ ? now - (last_.stamp + offset_) : std::numeric_limits<double>::quiet_NaN();
}

FrozenSensor Watchdog::frozenSensor(const VecX& commandedLengths, const VecX& commandedActive,
                                    const VecX& reference) noexcept {
  FrozenSensor frozen;
  if (!haveLast_ || !(settings_.frozenSensorTime > 0.0)) return frozen;
  if (referenceAtChange_.hasNaN()) referenceAtChange_ = reference;
  // How long the admitted samples have read the same: a robot that sends nothing valid any more is
  // stale, not frozen.
  const double still = last_.arrival - anyChangedAt_, moved = (reference - referenceAtChange_).cwiseAbs().maxCoeff();
  if (still > settings_.frozenSensorTime && moved > settings_.frozenSensorMotion)
    return {FrozenSensor::kEveryReading, still, moved};
  const int m = model_.m;
  for (int i = 0; i < m + model_.p; ++i) {
    const double command = i < m ? commandedLengths[i] : commandedActive[i - m];
    if (std::isnan(commandAtChange_[i])) commandAtChange_[i] = command;  // the command when it last changed
    const double still = last_.arrival - changedAt_[i], moved = std::abs(command - commandAtChange_[i]);
    if (frozen.index < 0 && still > settings_.frozenSensorTime && moved > settings_.frozenSensorMotion)
      frozen = {i, still, moved};
  }
  return frozen;
}

}  // namespace trispace
