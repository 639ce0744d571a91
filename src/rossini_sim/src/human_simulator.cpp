#include "rossini_sim/human_simulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace rossini_sim {

namespace {

using rossini_core::Vec3;

/// Moves `current` toward `target` by at most `max_step`; returns true when it arrives.
bool moveToward(Vec3& current, const Vec3& target, double max_step) {
  const Vec3 delta = target - current;
  const double distance = delta.norm();
  if (distance <= max_step) {
    current = target;
    return true;
  }
  current += delta * (max_step / distance);
  return false;
}

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

HumanSimulator::HumanSimulator(rossini_core::HumanModel model, HumanScript script,
                               std::map<std::string, rossini_core::Aabb> areas)
    : model_(std::move(model)), script_(std::move(script)), areas_(std::move(areas)) {
  neutral_ = model_.neutralPositions();
  const char* sides[2] = {"l_", "r_"};
  for (std::size_t s = 0; s < 2; ++s) {
    Arm& arm = arms_[s];
    const std::string p = sides[s];
    arm.shoulder = model_.jointIndex(p + "shoulder");
    arm.elbow = model_.jointIndex(p + "elbow");
    arm.wrist = model_.jointIndex(p + "wrist");
    arm.hand = model_.jointIndex(p + "hand");
    arm.upper_length = (neutral_[arm.elbow] - neutral_[arm.shoulder]).norm();
    arm.fore_length = (neutral_[arm.wrist] - neutral_[arm.elbow]).norm();
    arm.hand_length = (neutral_[arm.hand] - neutral_[arm.wrist]).norm();
    arm.side = s == 0 ? 1.0 : -1.0;
    arm.wrist_local = clampToReach(arm, neutral_[arm.wrist]);
  }
  for (const auto& seg : script_.segments)
    if (seg.type == HumanSegment::Type::WorkAt && !areas_.count(seg.area))
      throw std::invalid_argument(script_.file + ": segments[" + std::to_string(seg.index) + "].area: unknown area '" +
                                  seg.area + "'");
  position_ = script_.start_position;
  yaw_ = script_.start_yaw;
}

Eigen::Isometry3d HumanSimulator::bodyPose() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw_, Vec3::UnitZ()).toRotationMatrix();
  t.translation() = position_;
  return t;
}

Vec3 HumanSimulator::clampToReach(const Arm& arm, const Vec3& wrist_local) const {
  const Vec3& shoulder = neutral_[arm.shoulder];
  const Vec3 offset = wrist_local - shoulder;
  const double reach = arm.upper_length + arm.fore_length - 1e-4;
  const double inner = std::abs(arm.upper_length - arm.fore_length) + 1e-3;
  const double d = offset.norm();
  if (d > reach) return shoulder + offset * (reach / d);
  if (d < inner) return shoulder + (d > 1e-9 ? offset / d : Vec3(0.0, 0.0, -1.0)) * inner;
  return wrist_local;
}

void HumanSimulator::turnToward(const Vec3& point, double dt, double turn_rate) {
  const Vec3 delta = point - position_;
  if (std::hypot(delta.x(), delta.y()) < 1e-6) return;
  const double error = wrapAngle(std::atan2(delta.y(), delta.x()) - yaw_);
  const double max_turn = turn_rate * dt;
  yaw_ = wrapAngle(yaw_ + std::clamp(error, -max_turn, max_turn));
}

bool HumanSimulator::walkToward(const Vec3& goal, double speed, double stop_distance, double dt, double turn_rate) {
  const Vec3 target(goal.x(), goal.y(), 0.0);
  const Vec3 delta = target - position_;
  const double distance = delta.norm();
  const double remaining = distance - stop_distance;
  turnToward(target, dt, turn_rate);
  if (remaining <= 1e-9) return true;
  const double advance = std::min(speed * dt, remaining);
  position_ += delta * (advance / distance);
  return remaining - advance <= 1e-9;
}

bool HumanSimulator::moveWrist(Arm& arm, const Vec3& target_world, double speed, double dt) {
  const Vec3 target = clampToReach(arm, bodyPose().inverse() * target_world);
  return moveToward(arm.wrist_local, target, speed * dt);
}

void HumanSimulator::relaxWrist(Arm& arm, double dt) {
  moveToward(arm.wrist_local, clampToReach(arm, neutral_[arm.wrist]), kFreeWristSpeed * dt);
}

void HumanSimulator::replaceSegments(std::vector<HumanSegment> segments) {
  for (std::size_t i = 0; i < segments.size(); ++i) {
    segments[i].index = i;
    if (segments[i].type == HumanSegment::Type::WorkAt && !areas_.count(segments[i].area))
      throw std::invalid_argument("human simulator: replacement segment " + std::to_string(i) + ": unknown area '" +
                                  segments[i].area + "'");
  }
  script_.segments = std::move(segments);
  segment_ = 0;
  segment_time_ = 0.0;
  phase_ = 0;
  task_motion_.reset();
  end_times_.clear();
}

void HumanSimulator::finishSegment() {
  end_times_.push_back(time_);
  ++segment_;
  segment_time_ = 0.0;
  phase_ = 0;
  task_motion_.reset();
}

std::optional<double> HumanSimulator::taskProgress() const {
  if (!task_motion_ || finished()) return std::nullopt;
  return task_motion_->pathProgress(segment_time_ / work_time_);
}

void HumanSimulator::step(double dt, const LinkLookup& links) {
  if (!(dt > 0.0)) throw std::invalid_argument("human simulator: dt must be > 0 s");
  time_ += dt;
  Arm& left = arms_[0];
  Arm& right = arms_[1];
  if (finished()) {
    relaxWrist(left, dt);
    relaxWrist(right, dt);
    return;
  }
  const HumanSegment& seg = script_.segments[segment_];
  using Type = HumanSegment::Type;
  switch (seg.type) {
    case Type::WalkTo:
    case Type::Leave:
      if (!seg.hold_arms) {
        relaxWrist(left, dt);
        relaxWrist(right, dt);
      }
      if (walkToward(seg.point, seg.speed, 0.0, dt, seg.turn_rate)) finishSegment();
      break;
    case Type::Reach: {
      Arm& active = seg.wrist == 'l' ? left : right;
      relaxWrist(seg.wrist == 'l' ? right : left, dt);
      if (moveWrist(active, seg.point, seg.speed, dt)) finishSegment();
      break;
    }
    case Type::WorkAt: {
      const rossini_core::Aabb& box = areas_.at(seg.area);
      const Vec3 centre = (box.min + box.max) / 2.0;
      const Vec3 work_point(centre.x(), centre.y(), std::clamp(kWorkHeight, box.min.z(), box.max.z()));
      turnToward(work_point, dt);
      if (!seg.motion.task.empty()) {
        if (!task_motion_) {
          task_motion_.emplace(seg.motion.task, seg.motion.amplitude, seg.motion.variation);
          const double start = time_ - dt;
          work_time_ = seg.motion.end_time >= 0.0   ? std::max(kMinWorkTime, seg.motion.end_time - start)
                       : seg.motion.work_time > 0.0 ? seg.motion.work_time
                                                    : seg.duration;
          task_wrist_speed_ = std::max(kFreeWristSpeed, 1.5 * task_motion_->peakSpeed(work_time_));
        }
        segment_time_ += dt;
        const auto [l, r] = task_motion_->offsets(segment_time_ / work_time_);
        const Eigen::Matrix3d body = bodyPose().linear();
        const Vec3 lateral = body * Vec3::UnitY();
        moveWrist(left, work_point + lateral * kWorkHalfSpacing + body * l, task_wrist_speed_, dt);
        moveWrist(right, work_point - lateral * kWorkHalfSpacing + body * r, task_wrist_speed_, dt);
        if (segment_time_ >= seg.duration) finishSegment();
        break;
      }
      segment_time_ += dt;
      const double offset = seg.motion.amplitude * std::sin(2.0 * M_PI * segment_time_ / seg.motion.period);
      const Vec3 lateral = bodyPose().linear() * Vec3::UnitY();
      const double wrist_speed = std::max(kFreeWristSpeed, 4.0 * M_PI * seg.motion.amplitude / seg.motion.period);
      moveWrist(left, work_point + lateral * (kWorkHalfSpacing + offset), wrist_speed, dt);
      moveWrist(right, work_point + lateral * (-kWorkHalfSpacing + offset), wrist_speed, dt);
      if (segment_time_ >= seg.duration) finishSegment();
      break;
    }
    case Type::Stand:
      if (!seg.hold_arms) {
        relaxWrist(left, dt);
        relaxWrist(right, dt);
      }
      segment_time_ += dt;
      if (segment_time_ >= seg.duration) finishSegment();
      break;
    case Type::Approach: {
      relaxWrist(left, dt);
      relaxWrist(right, dt);
      const std::optional<Vec3> link = links(seg.link);
      if (link && walkToward(*link, seg.speed, seg.stop_distance, dt)) finishSegment();
      break;
    }
    case Type::Hinder:
      relaxWrist(left, dt);
      relaxWrist(right, dt);
      if (phase_ == 0) {
        if (walkToward(seg.point, seg.speed, 0.0, dt)) phase_ = 1;
      } else {
        segment_time_ += dt;
        if (segment_time_ >= seg.duration) finishSegment();
      }
      break;
    case Type::Touch: {
      relaxWrist(left, dt);
      const std::optional<Vec3> link = links(seg.link);
      if (!link) {
        relaxWrist(right, dt);
        break;
      }
      if (phase_ == 0) {
        relaxWrist(right, dt);
        if (walkToward(*link, std::max(seg.speed, 0.5), kTouchStandOff, dt)) phase_ = 1;
      } else {
        turnToward(*link, dt);
        // Contact once the wrist is on the link (or as close as the arm reaches); then hold it there.
        const bool on_link = moveWrist(right, *link, seg.speed, dt);
        if (phase_ == 1 && on_link) phase_ = 2;
        if (phase_ == 2) {
          segment_time_ += dt;
          if (segment_time_ >= seg.duration) finishSegment();
        }
      }
      break;
    }
  }
}

std::vector<Vec3> HumanSimulator::jointPositions() const {
  const Eigen::Isometry3d body = bodyPose();
  std::vector<Vec3> local = neutral_;
  for (const Arm& arm : arms_) {
    const Vec3& s = neutral_[arm.shoulder];
    const Vec3& w = arm.wrist_local;
    const Vec3 axis = w - s;
    const double d = axis.norm();
    const Vec3 u = axis / d;
    // Two-link IK: the elbow on the circle of the two spheres, toward a pole below and outside the arm.
    const double along = (arm.upper_length * arm.upper_length - arm.fore_length * arm.fore_length + d * d) / (2.0 * d);
    const double height = std::sqrt(std::max(0.0, arm.upper_length * arm.upper_length - along * along));
    Vec3 pole = Vec3(-0.2, 0.4 * arm.side, -1.0) - u * u.dot(Vec3(-0.2, 0.4 * arm.side, -1.0));
    if (pole.norm() < 1e-6) pole = Vec3(-1.0, 0.0, 0.0) - u * u.dot(Vec3(-1.0, 0.0, 0.0));
    const Vec3 elbow = s + u * along + pole.normalized() * height;
    const Vec3 forearm = (w - elbow).normalized();
    local[arm.elbow] = elbow;
    local[arm.wrist] = w;
    local[arm.hand] = w + forearm * arm.hand_length;
  }
  std::vector<Vec3> out;
  out.reserve(local.size());
  for (const Vec3& p : local) out.push_back(body * p);
  return out;
}

std::vector<rossini_core::Capsule> HumanSimulator::capsules() const { return model_.capsulesAt(jointPositions()); }

}  // namespace rossini_sim
