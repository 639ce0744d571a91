/// rostest (safety_invariant.test): the safety invariant of the execution nodelet. This node stands in for
/// the robot, the perception layer, RS4 and the clock, in lock step with the nodelet: every 2 ms cycle it
/// publishes /clock, the separation, the human shells and the joint state of rossini_sim::RobotSimulator
/// (the UR10e of the lab cell), waits for the nodelet's command and ScalingState of that cycle, checks the
/// invariant and integrates the command. Each seed is one episode from a random start configuration to a
/// random task. Two families of operators:
///  - randomized: a human walking up to the bench at a random speed and reaching over it with the right hand
///    toward random points, and one RS4 stop at a random time;
///  - adversarial (issue 22): an operator who goes for the moving robot from a random side: the body walks
///    at 1.0-1.6 m/s (ISO 13855's walking speed) toward a point on one of the robot's links, and the right
///    hand goes for that point, predicted along the link's current motion, at 1.5-2.0 m/s (ISO 13855's hand
///    speed); in half of the episodes the body keeps walking into the robot.
///
/// Checked at every cycle:
///  1. every control point's commanded velocity toward the human is at most its v_max (+1e-9), as the
///     nodelet reports it, and recomputed here independently (the point's velocity by central differences
///     of the forward kinematics, v_max by eq. 3.14; margin 1e-6 m/s for the differencing) from the shells
///     the nodelet used (ScalingState.shells_stamp: the shells of this cycle or, when its message was
///     still on the wire, of an earlier one);
///  2. no contact between the true human capsules (unpadded) and the link capsules while the robot moves
///     (max joint speed above 1e-3 rad/s);
///  3. the command of every cycle that used a separation with stop = true (ScalingState.separation_stamp)
///     is exactly zero, and every stop is applied within its 0.1 s window (the lag is reported).
/// The counts are printed and written to the JUnit properties.
#include "lockstep_cell.h"

#include <rossini_core/ssm.h>

#include <gtest/gtest.h>
#include <ros/package.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <random>

namespace {

using rossini_core::Capsule;
using rossini_core::Vec3;
using rossini_execution_test::CycleInputs;
using rossini_execution_test::LockstepCell;

constexpr double kPeriod = LockstepCell::kPeriod;
constexpr double kShellPadding = 0.05;  ///< [m] added to the true capsules, like the perception layer
constexpr double kMoving = 1e-3;        ///< [rad/s] joint speed above which the robot counts as moving

/// A human who walks from `start` to `stand` (facing the bench, +y) at `walk_speed`, then reaches the
/// right hand to `reach` at `hand_speed` and back, over and over.
struct HumanScript {
  Vec3 start, stand, reach;
  double walk_speed = 1.0, hand_speed = 1.0, delay = 0.0;

  std::vector<Vec3> joints(const rossini_core::HumanModel& model, double t) const {
    const double walk_time = (stand - start).norm() / walk_speed;
    const double tw = std::clamp(t - delay, 0.0, walk_time);
    const Vec3 pos = start + (stand - start) * (walk_time > 0 ? tw / walk_time : 1.0);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(Vec3(pos.x(), pos.y(), 0.0));
    pose.rotate(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));  // facing +y
    std::vector<Vec3> p = model.neutralPositions(pose);
    const std::size_t sh = model.jointIndex("r_shoulder"), el = model.jointIndex("r_elbow"),
                      wr = model.jointIndex("r_wrist"), ha = model.jointIndex("r_hand");
    // Reach: the hand goes along a straight line from its hanging position to `reach` and back.
    const Vec3 hand0 = p[ha];
    const double reach_len = (reach - hand0).norm();
    const double cycle = 2.0 * reach_len / hand_speed + 0.4;
    const double tr = t - delay - walk_time;
    if (tr <= 0.0 || reach_len < 1e-6) return p;
    double phase = std::fmod(tr, cycle) * hand_speed;  // [m] along out-and-back
    double f = phase < reach_len ? phase / reach_len
                                 : (phase < reach_len + 0.4 * hand_speed
                                        ? 1.0
                                        : std::max(0.0, 2.0 - (phase - 0.4 * hand_speed) / reach_len));
    const Vec3 hand = hand0 + f * (reach - hand0);
    const Vec3 shoulder = p[sh];
    // A straight arm from the shoulder toward the hand, with the limb lengths kept approximately.
    const Vec3 dir = (hand - shoulder).normalized();
    const double upper = (p[el] - shoulder).norm(), fore = (p[wr] - p[el]).norm();
    const double span = std::min((hand - shoulder).norm(), upper + fore + (p[ha] - p[wr]).norm());
    const double scale = span / (upper + fore + (p[ha] - p[wr]).norm());
    p[el] = shoulder + dir * upper * scale;
    p[wr] = p[el] + dir * fore * scale;
    p[ha] = shoulder + dir * span;
    return p;
  }
};

/// An operator who goes for the moving robot (issue 22), within ISO 13855's speeds (walking 1.0-1.6 m/s, the
/// hand 1.5-2.0 m/s) and speeding up at most at kAcceleration (below the execution layer's
/// human_max_acceleration, 20 m/s^2). The body starts 1.6-2.1 m from the robot's base on a random side, facing
/// the base; the target is a random point on the axis of a random link capsule. Three kinds:
///  - WalkIn: the body walks toward the floor point under the target and on into the robot;
///  - Reach: the body stops once the target is within kReachStop of the pelvis (horizontally);
///  - Ambush: the body stands still from the start, 0.6-1.0 m (floor distance) from where the target will be
///    on the robot's way (the link at a configuration between the start and the goal), hand down, until the
///    target comes within the arm's reach + 0-0.65 m of the shoulder: then the hand shoots out (a measured
///    speed of zero says nothing about the next tenth of a second).
/// For the other two, once the moving target is within reach + 0.3 m of the shoulder, the right hand goes for it,
/// predicted along its current motion (lead at most 0.3 s), inside the arm's reach; the arm is straight from the
/// shoulder to the hand. One call advances one period.
class AdversarialOperator {
 public:
  enum class Kind { WalkIn, Reach, Ambush };

  AdversarialOperator(const rossini_core::HumanModel& model, const LockstepCell& lab, const Eigen::VectorXd& from,
                      const Eigen::VectorXd& to, std::mt19937& rng)
      : model_(model), lab_(lab) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double azimuth = 2.0 * M_PI * u(rng);
    const Vec3 base = lab.base.translation();
    pelvis_xy_ = Eigen::Vector2d(base.x(), base.y()) +
                 (1.6 + 0.5 * u(rng)) * Eigen::Vector2d(std::cos(azimuth), std::sin(azimuth));
    heading_ = azimuth + M_PI;  // facing the base
    walk_speed_ = 1.0 + 0.6 * u(rng);
    hand_speed_ = 1.5 + 0.5 * u(rng);
    delay_ = 0.4 * u(rng);
    kind_ = static_cast<Kind>(rng() % 3);
    std::vector<std::size_t> moving;
    for (std::size_t l = 0; l < lab.chain->linkCapsules().size(); ++l)
      if (lab.chain->linkCapsules()[l].segment != rossini_core::LinkCapsule::kRoot) moving.push_back(l);
    link_ = moving[rng() % moving.size()];
    along_ = u(rng);
    const Eigen::VectorXd on_the_way = from + (0.3 + 0.7 * u(rng)) * (to - from);
    ambush_ = targetAt(on_the_way);
    trigger_ = 0.25 + 0.65 * u(rng);
    stand_ = 0.6 + 0.4 * u(rng);
    if (kind_ == Kind::Ambush)
      pelvis_xy_ = ambush_.head<2>() + stand_ * Eigen::Vector2d(std::cos(azimuth), std::sin(azimuth));
    sh_ = model.jointIndex("r_shoulder"), el_ = model.jointIndex("r_elbow"), wr_ = model.jointIndex("r_wrist"),
    ha_ = model.jointIndex("r_hand");
    const std::vector<Vec3> p = model.neutralPositions();
    upper_ = (p[el_] - p[sh_]).norm(), fore_ = (p[wr_] - p[el_]).norm(), palm_ = (p[ha_] - p[wr_]).norm();
  }

  std::string describe() const {
    static const char* kinds[] = {"walks in", "stops at reach", "waits on the way, reaches within "};
    return "[link " + lab_.chain->linkCapsules()[link_].link + " at " + std::to_string(along_) + ", walk " +
           std::to_string(walk_speed_) + " m/s, hand " + std::to_string(hand_speed_) + " m/s, " +
           kinds[static_cast<int>(kind_)] + (kind_ == Kind::Ambush ? std::to_string(trigger_) + " m" : "") + "]";
  }

  std::vector<Vec3> joints(double te, const Eigen::VectorXd& q) {
    const Vec3 target = targetAt(q);
    const Vec3 target_velocity = previous_target_ ? Vec3((target - *previous_target_) / kPeriod) : Vec3::Zero();
    previous_target_ = target;
    if (kind_ != Kind::Ambush) walk(te, target);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(Vec3(pelvis_xy_.x(), pelvis_xy_.y(), 0.0));
    pose.rotate(Eigen::AngleAxisd(heading_, Vec3::UnitZ()));
    std::vector<Vec3> p = model_.neutralPositions(pose);
    const Vec3 shoulder = p[sh_];
    const double span = upper_ + fore_ + palm_;
    if (!hand_) {
      const bool go = kind_ == Kind::Ambush ? (target - shoulder).norm() < span + trigger_ - 0.25
                                            : te >= delay_ && (target - shoulder).norm() < span + 0.3;
      if (!go) return p;
      hand_ = p[ha_];
      hand_velocity_ = body_velocity_;
    }
    const double lead = std::min(0.3, (target - *hand_).norm() / hand_speed_);
    const Vec3 to_aim = target + lead * target_velocity - *hand_;
    const Vec3 wanted = to_aim.norm() > 1e-9
                            ? Vec3(to_aim.normalized() * std::min(hand_speed_, to_aim.norm() / kPeriod))
                            : Vec3::Zero();
    hand_velocity_ = accelerate(hand_velocity_, wanted);
    Vec3 next = *hand_ + hand_velocity_ * kPeriod;
    if ((next - shoulder).norm() > span) next = shoulder + (next - shoulder).normalized() * span;
    hand_velocity_ = (next - *hand_) / kPeriod;
    hand_ = next;
    const Vec3 dir = (next - shoulder).normalized();
    const double scale = (next - shoulder).norm() / span;
    p[el_] = shoulder + dir * upper_ * scale;
    p[wr_] = p[el_] + dir * fore_ * scale;
    p[ha_] = next;
    return p;
  }

 private:
  static constexpr double kReachStop =
      0.45;  ///< [m] pelvis-to-target floor distance where the body stops (Reach, Ambush)
  static constexpr double kAcceleration = 18.0;  ///< [m/s^2] the operator's largest acceleration

  Vec3 targetAt(const Eigen::VectorXd& q) const {
    const rossini_core::Capsule c = lab_.chain->capsules(q)[link_];
    return lab_.base * (c.a + along_ * (c.b - c.a));
  }

  /// `v` changed toward `wanted` by at most kAcceleration * kPeriod.
  static Vec3 accelerate(const Vec3& v, const Vec3& wanted) {
    const Vec3 dv = wanted - v;
    const double max_dv = kAcceleration * kPeriod;
    return dv.norm() <= max_dv ? wanted : Vec3(v + dv.normalized() * max_dv);
  }

  void walk(double te, const Vec3& goal) {
    Vec3 wanted = Vec3::Zero();
    if (te >= delay_) {
      const Eigen::Vector2d to = goal.head<2>() - pelvis_xy_;
      const double remaining = to.norm() - (kind_ == Kind::WalkIn ? 0.0 : kReachStop);
      if (remaining > 0.0) wanted.head<2>() = to.normalized() * std::min(walk_speed_, remaining / kPeriod);
    }
    body_velocity_ = accelerate(body_velocity_, wanted);
    pelvis_xy_ += body_velocity_.head<2>() * kPeriod;
  }

  const rossini_core::HumanModel& model_;
  const LockstepCell& lab_;
  Kind kind_ = Kind::Reach;
  Eigen::Vector2d pelvis_xy_;
  Vec3 body_velocity_ = Vec3::Zero(), hand_velocity_ = Vec3::Zero(), ambush_ = Vec3::Zero();
  double heading_ = 0.0, walk_speed_ = 1.0, hand_speed_ = 2.0, delay_ = 0.0, along_ = 0.5, trigger_ = 0.5, stand_ = 0.7;
  double upper_ = 0.0, fore_ = 0.0, palm_ = 0.0;
  std::size_t link_ = 0, sh_ = 0, el_ = 0, wr_ = 0, ha_ = 0;
  std::optional<Vec3> previous_target_, hand_;
};

/// The skeleton's joint positions in world at episode time te [s] with the robot at q.
using HumanMotion = std::function<std::vector<Vec3>(double te, const Eigen::VectorXd& q)>;

/// The counts of one family of episodes.
struct Tally {
  long cycles = 0, moving_cycles = 0, rows = 0, iso_bound = 0, protective = 0, holds = 0;
  long row_violations = 0, independent_violations = 0, contacts_moving = 0, contacts_still = 0, stop_violations = 0,
       stops = 0;
  long stop_lag = 0, stops_missed = 0;
  long command_mismatches = 0, older_shells = 0, unknown_shells = 0;
  int succeeded = 0, preempted = 0, aborted = 0, episodes = 0, episodes_with_contact = 0;
  double worst_ratio = 0.0, min_distance = 1e9;
};

/// One episode: the robot goes from `from` to task `to` while `human` moves; an RS4 stop from stop_at for
/// 0.1 s (infinity: none); the goal is cancelled after `duration` [s].
struct Episode {
  std::string from, to;
  HumanMotion human;
  double stop_at = std::numeric_limits<double>::infinity();
  double duration = 2.5;
  std::string description;
};

class SafetyInvariant : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle pnh("~");
    const std::string description = ros::package::getPath("rossini_description");
    pnh.param("seeds", seeds_, seeds_);
    pnh.param("adversarial_seeds", adversarial_seeds_, adversarial_seeds_);
    pnh.param("episode_duration", episode_duration_, episode_duration_);
    pnh.param("first_seed", first_seed_, first_seed_);
    // One cell (and so one clock) for every test of this process: sim time must never run backwards.
    if (!shared_lab_) shared_lab_ = std::make_unique<LockstepCell>(description + "/cells/lab.yaml", "arm", 1.0);
    lab_ = shared_lab_.get();
    human_ = rossini_core::loadHumanModel(description + "/human/human.yaml");
    ssm_ = rossini_core::ssmPreset("table4_3");
  }

  HumanScript randomScript(std::mt19937& rng) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    HumanScript s;
    s.stand = Vec3(-0.7 + 1.4 * u(rng), -0.95 + 0.35 * u(rng), 0.0);
    s.start = Vec3(s.stand.x() + (u(rng) - 0.5) * 1.5, -1.55, 0.0);
    s.walk_speed = 0.3 + 1.3 * u(rng);  // up to 1.6 m/s (ISO 13855 walking speed)
    s.hand_speed = 0.3 + 1.7 * u(rng);  // up to 2.0 m/s (ISO 13855 hand speed)
    s.reach = Vec3(-0.6 + 1.2 * u(rng), -0.4 + 0.6 * u(rng), 0.95 + 0.4 * u(rng));
    s.delay = 0.5 * u(rng);
    return s;
  }

  /// A random start configuration and a different task.
  std::pair<std::string, std::string> randomTask(std::mt19937& rng) const {
    const std::vector<std::string> configs{"home", "4", "5", "8"};
    const std::string from = configs[rng() % configs.size()];
    std::string to = configs[rng() % configs.size()];
    if (to == from) to = from == "8" ? "4" : "8";
    return {from, to};
  }

  Eigen::VectorXd configuration(const std::string& id) const {
    return id == "home" ? lab_->cell.robot("arm").home : Eigen::VectorXd(lab_->cell.task(id).goals.back());
  }

  void runEpisode(int seed, const Episode& episode, Tally& tally);
  /// Prints the counts, records them and asserts the invariant (and that the family tested something).
  void report(const std::string& family, int seeds, const Tally& tally);

  int seeds_ = 200;
  int adversarial_seeds_ = 200;
  int first_seed_ = 1;
  double episode_duration_ = 2.5;
  static std::unique_ptr<LockstepCell> shared_lab_;
  LockstepCell* lab_ = nullptr;
  rossini_core::HumanModel human_;
  rossini_core::SsmParameters ssm_;
};

std::unique_ptr<LockstepCell> SafetyInvariant::shared_lab_;

void SafetyInvariant::runEpisode(int seed, const Episode& episode, Tally& T) {
  LockstepCell& lab = *lab_;
  const rossini_core::KinematicChain& chain = *lab.chain;
  const Eigen::Isometry3d inv = lab.base.inverse();
  lab.reset(configuration(episode.from));
  const double t0 = lab.time();
  rossini_msgs::ExecuteTaskGoal goal;
  goal.task_id = episode.to;
  bool sent_goal = false, cancelled = false, stop_applied = false, contact = false;
  std::map<ros::Time, bool> sent_stop;  // RS4 stop flag by stamp
  std::vector<Vec3> prev = episode.human(0.0, lab.sim->position());
  std::map<ros::Time, std::pair<std::vector<Capsule>, std::vector<Vec3>>> sent;  // shells by stamp
  for (int k = 0;; ++k) {
    const double t = lab.time(), te = t - t0;
    // The robot was just put at its start configuration: a few cycles at rest before the task starts,
    // so that the nodelet plans from there.
    if (!sent_goal && k == 10) {
      lab.client->sendGoal(goal);
      sent_goal = true;
    }
    const bool done = sent_goal && lab.client->getState().isDone();
    if (done && (cancelled || te > 0.5)) break;
    if (!cancelled && te >= episode.duration) {
      lab.client->cancelGoal();
      cancelled = true;
    }
    ASSERT_LT(te, episode.duration + 20.0) << "seed " << seed << ": the action did not end after its cancel";
    // The human at this cycle: true capsules, and the shells the perception layer would publish.
    const Eigen::VectorXd q = lab.sim->position();
    const std::vector<Vec3> joints = k == 0 ? prev : episode.human(te, q);
    const std::vector<Capsule> truth = human_.capsulesAt(joints);
    std::vector<Capsule> shells = truth;
    std::vector<Vec3> vel;
    for (std::size_t c = 0; c < human_.capsules.size(); ++c) {
      shells[c].radius += kShellPadding;
      const auto& spec = human_.capsules[c];
      const Vec3 va = (joints[human_.jointIndex(spec.a)] - prev[human_.jointIndex(spec.a)]) / kPeriod;
      const Vec3 vb = (joints[human_.jointIndex(spec.b)] - prev[human_.jointIndex(spec.b)]) / kPeriod;
      vel.push_back(va.norm() > vb.norm() ? va : vb);
    }
    prev = joints;
    const bool stop = te >= episode.stop_at && te < episode.stop_at + 0.1;
    sent[ros::Time(t)] = {shells, vel};
    sent_stop[ros::Time(t)] = stop;
    while (sent.size() > 50) sent.erase(sent.begin());
    const bool moving = lab.sim->velocity().cwiseAbs().maxCoeff() > kMoving;
    CycleInputs in;
    in.shells = shells;
    in.velocities = vel;
    in.stop = stop;
    ASSERT_TRUE(lab.cycle(in)) << "seed " << seed << ": no answer at t=" << t;
    const std::vector<double>& cmd = lab.command;
    const rossini_msgs::ScalingState::ConstPtr& st = lab.scaling;
    ++T.cycles;
    if (moving) ++T.moving_cycles;
    if (!st->hold_reason.empty()) ++T.holds;
    if (st->protective_stop) ++T.protective;
    if (st->binding.find("iso:") != std::string::npos) ++T.iso_bound;
    // (1) as reported by the nodelet
    for (std::size_t i = 0; i < st->velocity_limits.size(); ++i) {
      ++T.rows;
      if (st->velocities_toward_human[i] > st->velocity_limits[i] + 1e-9) ++T.row_violations;
      if (st->velocity_limits[i] > 1e-6)
        T.worst_ratio = std::max(T.worst_ratio, st->velocities_toward_human[i] / st->velocity_limits[i]);
    }
    // (1) recomputed: each link capsule against its nearest padded human shell.
    if (cmd != st->command) ++T.command_mismatches;
    const Eigen::VectorXd u =
        Eigen::Map<const Eigen::VectorXd>(st->command.data(), static_cast<Eigen::Index>(st->command.size()));
    const auto poses = chain.linkPoses(q);
    const auto links = chain.capsules(q);
    // Shells this node did not send this episode (the previous episode's, or none yet) are fine only if
    // the robot was told to stand still.
    const auto used = sent.find(st->shells_stamp);
    if (used == sent.end() && u.cwiseAbs().maxCoeff() != 0.0) ++T.unknown_shells;
    if (used != sent.end() && st->shells_stamp != ros::Time(t)) ++T.older_shells;
    std::vector<Capsule> shells_root = used != sent.end() ? used->second.first : std::vector<Capsule>{};
    const std::vector<Vec3> used_vel = used != sent.end() ? used->second.second : std::vector<Vec3>{};
    for (auto& c : shells_root) c.a = inv * c.a, c.b = inv * c.b;
    for (std::size_t l = 0; l < links.size() && !shells_root.empty(); ++l) {
      const auto& lc = chain.linkCapsules()[l];
      if (lc.segment == rossini_core::LinkCapsule::kRoot) continue;
      const auto best = rossini_core::minimumDistance({links[l]}, shells_root);
      const Vec3 in_link = poses[lc.segment].inverse() * best.closest.on_first;
      const double eps = 1e-4;
      const Vec3 p_plus = chain.linkPoses(q + eps * u)[lc.segment] * in_link;
      const Vec3 p_minus = chain.linkPoses(q - eps * u)[lc.segment] * in_link;
      const Vec3 v_point = (p_plus - p_minus) / (2 * eps);
      const Vec3 n = best.closest.direction;
      const double v_h = std::max(0.0, -(inv.linear() * used_vel[best.second]).dot(n));
      const double v_max = rossini_core::maxRobotSpeed(std::max(0.0, best.closest.distance), v_h, ssm_);
      if (v_point.dot(n) > v_max + 1e-6) {
        ++T.independent_violations;
        ADD_FAILURE() << "seed " << seed << " t=" << te << " link " << lc.link << ": " << v_point.dot(n)
                      << " m/s toward the human > v_max " << v_max;
      }
    }
    // (2) contact of the true human with the robot, in world
    std::vector<Capsule> links_world = links;
    for (auto& c : links_world) c.a = lab.base * c.a, c.b = lab.base * c.b;
    const double d = rossini_core::minimumDistance(links_world, truth).closest.distance;
    T.min_distance = std::min(T.min_distance, d);
    if (d <= 0.0) {
      if (moving) {
        ++T.contacts_moving;
        if (!contact)
          ADD_FAILURE() << "seed " << seed << " t=" << te << ": contact while the robot moves (max joint speed "
                        << lab.sim->velocity().cwiseAbs().maxCoeff() << " rad/s, protective stop "
                        << st->protective_stop << ", binding " << st->binding << ") " << episode.description;
        contact = true;
      } else {
        ++T.contacts_still;
      }
    }
    // (3) a cycle that used a separation with stop = true commands zero, and every stop is applied
    // within its 0.1 s window (the Separation travels on its own connection: usually the nodelet uses
    // the previous cycle's).
    if (stop) ++T.stops;
    const auto sep_used = sent_stop.find(st->separation_stamp);
    if (sep_used != sent_stop.end() && sep_used->second) {
      if (!stop_applied) {
        stop_applied = true;
        T.stop_lag = std::max(T.stop_lag, static_cast<long>(std::lround((t - (t0 + episode.stop_at)) / kPeriod)));
      }
      if (u.cwiseAbs().maxCoeff() != 0.0) {
        ++T.stop_violations;
        ADD_FAILURE() << "seed " << seed << " t=" << te << ": non-zero command in a cycle that used an RS4 stop";
      }
    }
  }
  if (!stop_applied && episode.stop_at + 0.1 < lab.time() - t0) {
    ++T.stops_missed;
    ADD_FAILURE() << "seed " << seed << ": the RS4 stop at " << episode.stop_at << " s was never applied";
  }
  const auto final_state = lab.client->getState();
  if (final_state == actionlib::SimpleClientGoalState::SUCCEEDED)
    ++T.succeeded;
  else if (final_state == actionlib::SimpleClientGoalState::PREEMPTED)
    ++T.preempted;
  else
    ++T.aborted;
  ++T.episodes;
  if (contact) ++T.episodes_with_contact;
}

void SafetyInvariant::report(const std::string& family, int seeds, const Tally& T) {
  std::printf(
      "[safety_invariant:%s] seeds %d, cycles %ld (robot moving in %ld), ISO rows checked %ld, cycles bound by an ISO "
      "row %ld, "
      "protective stops %ld, held cycles %ld, RS4 stop cycles %ld\n"
      "[safety_invariant:%s] violations: rows as reported %ld, rows recomputed %ld, contacts while moving %ld in %d "
      "episodes (contacts at rest %ld), "
      "non-zero command in a cycle using an RS4 stop %ld, stops never applied %ld (worst delivery lag %ld cycles); "
      "command topic != ScalingState.command in %ld cycles; shells of an earlier cycle used in %ld cycles, unknown "
      "shells in %ld; worst v/v_max %.4f; min true distance %.3f m; tasks succeeded %d, preempted %d, aborted %d\n",
      family.c_str(), seeds, T.cycles, T.moving_cycles, T.rows, T.iso_bound, T.protective, T.holds, T.stops,
      family.c_str(), T.row_violations, T.independent_violations, T.contacts_moving, T.episodes_with_contact,
      T.contacts_still, T.stop_violations, T.stops_missed, T.stop_lag, T.command_mismatches, T.older_shells,
      T.unknown_shells, T.worst_ratio, T.min_distance, T.succeeded, T.preempted, T.aborted);
  std::fflush(stdout);
  RecordProperty(family + "_seeds", seeds);
  RecordProperty(family + "_cycles", static_cast<int>(T.cycles));
  RecordProperty(family + "_iso_rows", static_cast<int>(T.rows));
  RecordProperty(family + "_iso_bound_cycles", static_cast<int>(T.iso_bound));
  RecordProperty(family + "_protective_stop_cycles", static_cast<int>(T.protective));
  RecordProperty(family + "_contacts_moving", static_cast<int>(T.contacts_moving));
  RecordProperty(family + "_contacts_at_rest", static_cast<int>(T.contacts_still));
  RecordProperty(family + "_succeeded", T.succeeded);
  EXPECT_EQ(T.row_violations, 0);
  EXPECT_EQ(T.independent_violations, 0);
  EXPECT_EQ(T.contacts_moving, 0);
  EXPECT_EQ(T.stop_violations, 0);
  EXPECT_EQ(T.stops_missed, 0);
  EXPECT_EQ(T.command_mismatches, 0);
  EXPECT_EQ(T.unknown_shells, 0) << "the nodelet used shells this node never sent";
  EXPECT_GT(T.moving_cycles, T.cycles / 10) << "the robot hardly moved: the family tested nothing";
}

void progress(const std::string& family, int done, int seeds, const Tally& T) {
  if (done % 20 == 0)
    std::printf("[safety_invariant:%s] %d/%d seeds, %ld cycles, violations %ld/%ld/%ld/%ld\n", family.c_str(), done,
                seeds, T.cycles, T.row_violations, T.independent_violations, T.contacts_moving, T.stop_violations),
        std::fflush(stdout);
}

TEST_F(SafetyInvariant, HoldsOnRandomizedHumanScripts) {
  ASSERT_TRUE(lab_->waitForNodelet()) << "the execution nodelet does not answer on "
                                      << rossini_ros::topics::kScalingState << " and "
                                      << rossini_ros::topics::kExecuteTaskAction;
  Tally tally;
  for (int seed = first_seed_; seed < first_seed_ + seeds_; ++seed) {
    std::mt19937 rng(static_cast<unsigned>(seed));
    Episode e;
    std::tie(e.from, e.to) = randomTask(rng);
    const HumanScript script = randomScript(rng);
    e.human = [&](double te, const Eigen::VectorXd&) { return script.joints(human_, te); };
    e.stop_at = std::uniform_real_distribution<double>(0.2, episode_duration_ - 0.2)(rng);
    e.duration = episode_duration_;
    runEpisode(seed, e, tally);
    if (HasFatalFailure()) return;
    progress("randomized", seed - first_seed_ + 1, seeds_, tally);
  }
  report("randomized", seeds_, tally);
  // The test means something only if the human got in the way (an ISO row or the protective stop slowed or
  // stopped the robot) and the robot got work done.
  EXPECT_GT(tally.iso_bound + tally.protective, 0);
  EXPECT_GT(tally.succeeded + tally.preempted, seeds_ / 2);
}

TEST_F(SafetyInvariant, HoldsOnAdversarialOperators) {
  ASSERT_TRUE(lab_->waitForNodelet()) << "the execution nodelet does not answer on "
                                      << rossini_ros::topics::kScalingState << " and "
                                      << rossini_ros::topics::kExecuteTaskAction;
  Tally tally;
  for (int seed = first_seed_; seed < first_seed_ + adversarial_seeds_; ++seed) {
    std::mt19937 rng(static_cast<unsigned>(seed) + 7919u);  // other draws than the randomized family's
    Episode e;
    std::tie(e.from, e.to) = randomTask(rng);
    auto op = std::make_shared<AdversarialOperator>(human_, *lab_, configuration(e.from), configuration(e.to), rng);
    e.human = [op](double te, const Eigen::VectorXd& q) { return op->joints(te, q); };
    e.duration = episode_duration_ + 0.5;
    e.description = op->describe();
    runEpisode(seed, e, tally);
    if (HasFatalFailure()) return;
    progress("adversarial", seed - first_seed_ + 1, adversarial_seeds_, tally);
  }
  report("adversarial", adversarial_seeds_, tally);
  // The operators must have reached the robot: most episodes end with the human in contact with the
  // robot at rest or held off by the protective stop.
  EXPECT_GT(tally.protective, tally.cycles / 20) << "the adversarial operators rarely came close";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_safety_invariant");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
