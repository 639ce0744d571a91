// TaskExecution (one ExecuteTask goal, without ROS) on the lab cell: every result code, from the refusals of
// start() to the give-up rules, and a task carried out in closed loop with the ExecutionController and the
// simulated UR10e.
#include "rossini_execution/task_execution.h"

#include "lab_fixture.h"

#include <rossini_sim/robot_simulator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

using namespace rossini_execution;
using rossini_execution_test::Lab;

namespace {

constexpr double kTimeout = 2.0;  // [s] give_up_timeout of these tests

struct Fixture {
  /// `human_clearance`: the planner's and the horizon's padding of the human [m]
  explicit Fixture(double human_clearance = 0.21, TaskExecutionOptions options = {kTimeout, kMinTaskProgress})
      : supervisor(lab.model.chain(), lab.arm.base_pose.isometry(), lab.cell.static_geometry,
                   supervisorOptions(lab, human_clearance)),
        task(lab.cell, "arm", lab.arm.home, supervisor, options, [this] { return time; }) {}
  Lab lab;
  MotionSupervisor supervisor;
  double time = 0.0;  // [s] the clock of the TaskExecution
  TaskExecution task;

  static MotionSupervisorOptions supervisorOptions(const Lab& lab, double human_clearance) {
    MotionSupervisorOptions o;
    o.dynamic.qd_max = lab.model.chain().velocityLimits();
    o.dynamic.qdd_max = lab.model.accelerationLimits();
    o.give_up_timeout = kTimeout;
    o.human_clearance = o.horizon_clearance = human_clearance;
    return o;
  }
  /// A controller at rest at q (one cycle done, nothing wrong).
  TaskInputs atRest(const Eigen::VectorXd& q) const {
    TaskInputs in;
    in.controller.q = q;
    in.controller.binding = "delta_s";
    return in;
  }
  /// start(), then ticks with `in` every 0.05 s until the task ends or `limit` s have passed.
  TaskStep run(const std::string& id, const std::vector<std::string>& avoid, const TaskInputs& in,
               double limit = 3.0 * kTimeout) {
    TaskStep step = task.start(id, avoid, in);
    const double end = time + limit;
    while (step.outcome == TaskOutcome::Running && time < end) {
      if (!step.again) time += 0.05;
      step = task.tick(in);
    }
    return step;
  }
};

}  // namespace

TEST(TaskExecution, RefusesTasksItCannotDo) {
  seedPlanner(1);
  Fixture f;
  const TaskInputs in = f.atRest(f.lab.arm.home);
  TaskStep s = f.task.start("no_such_task", {}, in);
  EXPECT_EQ(s.outcome, TaskOutcome::UnknownTask);
  EXPECT_NE(s.reason.find("no_such_task"), std::string::npos) << s.reason;
  EXPECT_EQ(s.command, TaskStep::Command::Clear);
  EXPECT_FALSE(f.task.running());
  s = f.task.start("1", {}, in);  // T1, packaging the USB key: the human's (w_R = 1000)
  EXPECT_EQ(s.outcome, TaskOutcome::UnknownTask);
  EXPECT_NE(s.reason.find("not robot-capable"), std::string::npos) << s.reason;
  s = f.task.start("4", {"9"}, in);
  EXPECT_EQ(s.outcome, TaskOutcome::InvalidInput);
  EXPECT_NE(s.reason.find("area '9'"), std::string::npos) << s.reason;
  s = f.task.start("4", {"2"}, in);  // task 4's goals lie in area 2, which the human would occupy
  EXPECT_EQ(s.outcome, TaskOutcome::NoPlan);
  EXPECT_NE(s.reason.find("is in area 2"), std::string::npos) << s.reason;
}

// The cell's human_only areas (the Whirlpool cell's cyan zone) are kept out of every task, without avoid_areas.
TEST(TaskExecution, HumanOnlyAreasAreAlwaysKeptOut) {
  seedPlanner(1);
  Fixture f;
  const TaskInputs in = f.atRest(f.lab.arm.home);
  ASSERT_EQ(f.task.start("4", {}, in).outcome, TaskOutcome::Running) << "area 2 is shared in the lab cell";
  f.task.tick([&] {
    TaskInputs p = in;
    p.preempt_requested = true;
    return p;
  }());
  ASSERT_FALSE(f.task.running());
  for (auto& a : f.lab.cell.areas)
    if (a.id == "2") a.access = rossini_core::AreaSpec::Access::HumanOnly;
  TaskStep s = f.task.start("4", {}, in);
  EXPECT_EQ(s.outcome, TaskOutcome::NoPlan);
  EXPECT_NE(s.reason.find("is in area 2, which is human only"), std::string::npos) << s.reason;
  s = f.task.start("4", {"2"}, in);  // named again in avoid_areas: the same refusal
  EXPECT_EQ(s.outcome, TaskOutcome::NoPlan);
  EXPECT_NE(s.reason.find("human only"), std::string::npos) << s.reason;
}

TEST(TaskExecution, GoalsComeFromTheCellOrTheHomeConfiguration) {
  seedPlanner(1);
  Fixture f;
  const TaskInputs in = f.atRest(f.lab.arm.home);
  TaskStep s = f.task.start("4", {"1"}, in);  // area 1 is away from task 4
  ASSERT_EQ(s.outcome, TaskOutcome::Running) << s.reason;
  EXPECT_EQ(f.task.goals().size(), f.lab.cell.task("4").goals.size());
  EXPECT_EQ(s.goal_count, f.task.goals().size());
  EXPECT_TRUE(s.again);
  s = f.task.tick(in);
  EXPECT_EQ(s.command, TaskStep::Command::Follow);
  ASSERT_NE(s.trajectory, nullptr);
  EXPECT_LT((s.trajectory->position(0.0) - f.lab.arm.home).norm(), 1e-9) << "the plan starts where the robot stands";
  EXPECT_LT((s.trajectory->position(s.trajectory->endTime()) - f.task.goals()[0]).norm(), 1e-6);
  s = f.task.tick([&] {
    TaskInputs p = in;
    p.preempt_requested = true;
    return p;
  }());
  EXPECT_EQ(s.outcome, TaskOutcome::Preempted);
  EXPECT_EQ(s.command, TaskStep::Command::Clear);
  ASSERT_TRUE(s.hold.has_value());
  EXPECT_EQ(*s.hold, "");

  s = f.task.start("home", {}, f.atRest(f.lab.cell.task("4").goals[0]));
  ASSERT_EQ(s.outcome, TaskOutcome::Running);
  ASSERT_EQ(f.task.goals().size(), 1u);
  EXPECT_EQ(f.task.goals()[0], f.lab.arm.home);
}

// A goal the robot stands at needs no plan (the planner cannot make a path of no length: a task started where
// the previous one was abandoned threw out of the action thread and took the nodelet manager down).
TEST(TaskExecution, AGoalWhereTheRobotStandsIsReachedWithoutAPlan) {
  seedPlanner(1);
  Fixture f;
  TaskStep s = f.run("home", {}, f.atRest(f.lab.arm.home));
  EXPECT_EQ(s.outcome, TaskOutcome::Success) << s.reason;
  EXPECT_EQ(s.command, TaskStep::Command::Clear);
  EXPECT_EQ(s.replans, 0);

  Eigen::VectorXd near = f.lab.arm.home;
  near[0] += 0.5 * TaskExecution::kAtGoal;
  s = f.run("home", {}, f.atRest(near));
  EXPECT_EQ(s.outcome, TaskOutcome::Success) << s.reason;
}

TEST(TaskExecution, PlanningGivesUpWithTheCause) {
  seedPlanner(1);
  {
    Fixture f;  // no joint state ever arrives
    const TaskStep s = f.run("4", {}, TaskInputs{});
    EXPECT_EQ(s.outcome, TaskOutcome::InvalidInput);
    EXPECT_NE(s.reason.find("no joint state"), std::string::npos) << s.reason;
    EXPECT_GT(s.duration, kTimeout);
    EXPECT_LT(s.duration, kTimeout + 0.2);
  }
  {
    Fixture f;  // the human stands on the goal
    TaskInputs in = f.atRest(f.lab.arm.home);
    const rossini_core::Vec3 tool =
        f.lab.arm.base_pose.isometry() * f.lab.model.chain().tipPose(f.lab.cell.task("4").goals[0]).translation();
    in.human = std::vector<rossini_core::Capsule>{{tool, tool, 0.1}};
    const TaskStep s = f.run("4", {}, in);
    EXPECT_EQ(s.outcome, TaskOutcome::NoPlan);
    EXPECT_NE(s.reason.find("goal 0"), std::string::npos) << s.reason;
    EXPECT_GT(s.duration, kTimeout);
  }
  {
    Fixture f;  // preempted while the human blocks the goal
    TaskInputs in = f.atRest(f.lab.arm.home);
    in.preempt_requested = true;
    const TaskStep s = f.run("4", {}, in);
    EXPECT_EQ(s.outcome, TaskOutcome::Preempted);
    EXPECT_EQ(s.reason, "preempted while planning");
  }
}

TEST(TaskExecution, NoProgressGivesUpWithTheCauseOfTheHold) {
  struct Case {
    HoldCause cause;
    bool protective_stop;
    std::string hold;
    TaskOutcome outcome;
    std::string says;
  };
  const std::vector<Case> cases = {
      {HoldCause::None, true, "", TaskOutcome::Stopped, "protective separation distance"},
      {HoldCause::None, false, "", TaskOutcome::Stopped, "alpha is held at 0.000000 by delta_s"},
      {HoldCause::Rs4Stop, false, "RS4 stop: too close", TaskOutcome::Stopped, "RS4 stop"},
      {HoldCause::Held, false, "replanning failed: x", TaskOutcome::InfeasibleHorizon, "replanning failed"},
      {HoldCause::Shells, false, "human shells are stale", TaskOutcome::InvalidInput, "stale"},
      {HoldCause::Separation, false, "no RS4 separation received", TaskOutcome::InvalidInput, "RS4 separation"},
      {HoldCause::JointState, false, "joint state is not finite", TaskOutcome::InvalidInput, "not finite"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.says);
    seedPlanner(1);
    Fixture f;
    TaskInputs in = f.atRest(f.lab.arm.home);
    TaskStep s = f.task.start("4", {}, in);
    s = f.task.tick(in);  // planned; from now on the controller stays at s = 0
    ASSERT_EQ(s.command, TaskStep::Command::Follow);
    in.controller.hold_cause = c.cause;
    in.controller.protective_stop = c.protective_stop;
    in.controller.hold_reason = c.hold;
    const double started = f.time;
    while (s.outcome == TaskOutcome::Running && f.time < started + 3.0 * kTimeout) {
      f.time += 0.05;
      s = f.task.tick(in);
    }
    EXPECT_EQ(s.outcome, c.outcome) << toString(s.outcome) << ": " << s.reason;
    EXPECT_NE(s.reason.find(c.says), std::string::npos) << s.reason;
    EXPECT_NE(s.reason.find("no progress"), std::string::npos) << s.reason;
    EXPECT_GT(f.time - started, kTimeout);
    EXPECT_LT(f.time - started, kTimeout + 0.2);
  }
}

TEST(TaskExecution, AnExternalHoldIsNotALackOfProgress) {
  seedPlanner(1);
  Fixture f;
  TaskInputs in = f.atRest(f.lab.arm.home);
  TaskStep s = f.task.start("4", {}, in);
  s = f.task.tick(in);
  ASSERT_EQ(s.command, TaskStep::Command::Follow);
  in.controller.hold_cause = HoldCause::External;
  in.controller.hold_reason = "held by /execution/hold";
  const double held = f.time;
  while (f.time < held + 3.0 * kTimeout) {
    f.time += 0.05;
    s = f.task.tick(in);
    ASSERT_EQ(s.outcome, TaskOutcome::Running) << s.reason;
  }
  // Released, and still no progress: the give-up rule counts from the release.
  in.controller.hold_cause = HoldCause::None;
  in.controller.hold_reason.clear();
  const double released = f.time;
  while (s.outcome == TaskOutcome::Running && f.time < released + 3.0 * kTimeout) {
    f.time += 0.05;
    s = f.task.tick(in);
  }
  EXPECT_EQ(s.outcome, TaskOutcome::Stopped) << s.reason;
  EXPECT_GT(f.time - released, kTimeout);
  EXPECT_LT(f.time - released, kTimeout + 0.2);
}

TEST(TaskExecution, ProgressAlongTheTrajectoryKeepsTheTaskAlive) {
  // s advances by a tenth of min_progress per tick but steadily: progress, no give-up; then it stalls.
  seedPlanner(1);
  Fixture f;
  TaskInputs in = f.atRest(f.lab.arm.home);
  TaskStep s = f.task.start("4", {}, in);
  s = f.task.tick(in);
  ASSERT_EQ(s.command, TaskStep::Command::Follow);
  const double end = s.trajectory->endTime();
  in.controller.alpha = 0.5;
  double last_progress = -1.0;
  while (in.controller.s < end - 0.2) {
    f.time += 0.05;
    in.controller.s += 0.004;
    s = f.task.tick(in);
    ASSERT_EQ(s.outcome, TaskOutcome::Running) << s.reason;
    ASSERT_TRUE(s.feedback);
    EXPECT_GE(s.progress, last_progress);
    last_progress = s.progress;
  }
  EXPECT_GT(f.time, kTimeout) << "the test must outlast the timeout";
  in.controller.alpha = 0.0;
  const double stalled = f.time;
  while (s.outcome == TaskOutcome::Running && f.time < stalled + 3.0 * kTimeout) {
    f.time += 0.05;
    s = f.task.tick(in);
  }
  EXPECT_EQ(s.outcome, TaskOutcome::Stopped) << s.reason;
}

// A replan around the human lengthens the trajectory time left; the robot follows the new path steadily but
// slowly. Against the least time left before the replan that would be no progress for give_up_timeout (chapter 3
// on the mobile manipulator was aborted so while going round the operator at alpha 0.43); followed without rest
// or beta for replan_progress, the new path is the reference. Then the robot is held and replanned from rest
// again and again, s running on for less than replan_progress each time: no progress, the task gives up.
TEST(TaskExecution, AReplanAroundTheHumanIsProgressOnceTheRobotFollowsIt) {
  constexpr double kRate = 0.3;             // [s/s] trajectory time per second: alpha 0.3
  constexpr double kReplanProgress = 0.25;  // [s] of the replaced trajectory
  seedPlanner(1);
  Fixture f(0.02, {kTimeout, kMinTaskProgress, kReplanProgress});
  TaskInputs in = f.atRest(f.lab.cell.task("4").goals.back());
  TaskStep s = f.task.start("8", {}, in);
  s = f.task.tick(in);
  ASSERT_EQ(s.command, TaskStep::Command::Follow);
  const JointTrajectory planned = *s.trajectory;
  const Eigen::Isometry3d base = f.lab.arm.base_pose.isometry();
  const auto tool = [&](double t) { return base * f.lab.model.chain().tipPose(planned.position(t)).translation(); };
  std::optional<rossini_core::Vec3> ahead;
  for (double t = 0.05; t < planned.endTime() && !ahead; t += 0.01)
    if ((tool(t) - tool(0.0)).norm() > 0.15 && (tool(t) - tool(planned.endTime())).norm() > 0.15) ahead = tool(t);
  ASSERT_TRUE(ahead) << "no point of the path is 0.15 m from both its ends";
  in.controller.alpha = kRate;
  f.time += 0.05;
  s = f.task.tick(in);  // following, at s = 0: the time left is the planned trajectory's
  ASSERT_EQ(s.replan, ReplanKind::None) << s.replanned;
  in.human = std::vector<rossini_core::Capsule>{{*ahead, *ahead, 0.03}};
  f.time += 0.05;
  s = f.task.tick(in);
  ASSERT_EQ(s.replan, ReplanKind::Horizon) << s.replanned;
  const double lengthened = s.trajectory->endTime() - planned.endTime();
  // The old reference alone gives up: at kRate, s does not make up the lengthening within give_up_timeout.
  ASSERT_GT(lengthened, kRate * kTimeout + kMinTaskProgress) << "the way around is too short to test the rule";
  const double replanned = f.time;
  while (f.time < replanned + 3.0 * kTimeout) {
    f.time += 0.05;
    in.controller.s += 0.05 * kRate;
    s = f.task.tick(in);
    ASSERT_EQ(s.outcome, TaskOutcome::Running) << "at " << f.time - replanned << " s: " << s.reason;
  }
  // Held, replanned from rest, s runs on for 0.1 s (< replan_progress) before the robot is held again.
  const double held = f.time;
  int beta_replans = 0;
  while (s.outcome == TaskOutcome::Running && f.time < held + 3.0 * kTimeout) {
    in.controller.alpha = 0.0;
    in.controller.beta = true;
    f.time += 0.05;
    s = f.task.tick(in);
    if (s.replan != ReplanKind::Beta) continue;
    ++beta_replans;
    in.controller.alpha = kRate;
    in.controller.beta = false;
    for (int i = 0; i < 4 && s.outcome == TaskOutcome::Running; ++i) {
      f.time += 0.05;
      in.controller.s += 0.025;
      s = f.task.tick(in);
    }
  }
  EXPECT_EQ(s.outcome, TaskOutcome::Stopped) << s.reason;
  EXPECT_GE(beta_replans, 2);
  // Counted from the last progress before the hold: at most min_progress of trajectory time (at kRate) earlier.
  EXPECT_GT(f.time - held, kTimeout - kMinTaskProgress / kRate - 0.05);
  EXPECT_LT(f.time - held, kTimeout + 0.5);
  RecordProperty("lengthened", std::to_string(lengthened));
}

TEST(TaskExecution, CarriesOutATaskInClosedLoop) {
  // TaskExecution + ExecutionController + simulated UR10e at 500 Hz, the horizon ticked every 25 cycles
  // (20 Hz): all four goals of task 4 are reached, the feedback's progress rises along each.
  seedPlanner(2);
  Fixture f;
  ExecutionControllerOptions o;
  o.limits.qd_max = f.lab.model.chain().velocityLimits();
  o.limits.qd_min = -o.limits.qd_max;
  o.limits.qdd_max = f.lab.model.accelerationLimits();
  o.limits.qdd_min = -o.limits.qdd_max;
  o.limits.T_r = 0.002;
  o.ssm = rossini_core::ssmPreset("table4_3");
  o.use_separation = false;
  o.use_shells = false;
  ExecutionController controller(f.lab.model.chain(), f.lab.arm.base_pose.isometry(), o);
  rossini_sim::RobotSimulator robot{
      rossini_sim::RobotSimulatorConfig::fromModel(f.lab.model, f.lab.checker.chain(), 500.0, 25), f.lab.arm.home};
  ControlOutput out;
  auto inputs = [&] {
    TaskInputs in;
    in.controller.q = robot.position();
    in.controller.s = controller.s();
    in.controller.beta = controller.lastBeta();
    in.controller.finished = out.finished;
    in.controller.alpha = out.scaling.alpha;
    in.controller.hold_cause = out.hold_cause;
    in.controller.hold_reason = out.hold_reason;
    return in;
  };
  auto apply = [&](const TaskStep& s) {
    if (s.command == TaskStep::Command::Follow) controller.follow(*s.trajectory), out.finished = false;
    if (s.command == TaskStep::Command::Replace) controller.replace(*s.trajectory);
    if (s.command == TaskStep::Command::Clear) controller.clear();
    if (s.hold) controller.hold(*s.hold);
  };
  TaskStep s = f.task.start("4", {}, inputs());
  std::size_t reached = 0;
  double progress = 0.0;
  while (s.outcome == TaskOutcome::Running && f.time < 60.0) {
    apply(s);
    if (!s.again) {
      for (int i = 0; i < 25; ++i) {
        ControlInputs ci;
        ci.time = f.time;
        ci.q = robot.position();
        ci.q_dot = robot.velocity();
        out = controller.step(ci);
        robot.commandVelocity(std::vector<double>(out.q_dot_cmd.data(), out.q_dot_cmd.data() + out.q_dot_cmd.size()));
        robot.step();
        f.time += 0.002;
      }
    }
    const std::size_t goal = s.goal_index;
    s = f.task.tick(inputs());
    if (s.goal_index != goal) {
      EXPECT_LT((robot.position() - f.task.goals()[goal]).cwiseAbs().maxCoeff(), 2e-3) << "goal " << goal;
      ++reached, progress = 0.0;
    }
    if (s.feedback) {
      EXPECT_GE(s.progress, progress - 1e-9);
      progress = s.progress;
    }
  }
  apply(s);
  ASSERT_EQ(s.outcome, TaskOutcome::Success) << s.reason;
  EXPECT_EQ(reached + 1, f.task.goals().size());
  EXPECT_LT((robot.position() - f.task.goals().back()).cwiseAbs().maxCoeff(), 2e-3);
  EXPECT_EQ(s.replans, 0);
  EXPECT_EQ(s.command, TaskStep::Command::Clear);
  EXPECT_FALSE(controller.hasTrajectory());
  RecordProperty("task_duration", std::to_string(s.duration));
}

TEST(TaskExecution, ReplansSayWhyTheyHappened) {
  // The kind of each replan is a field of the step (and of the ExecuteTask feedback), not log text.
  seedPlanner(1);
  Fixture f(0.02);
  TaskInputs in = f.atRest(f.lab.cell.task("4").goals.back());  // from area 2 to task 8's goals in area 3
  TaskStep s = f.task.start("8", {}, in);
  s = f.task.tick(in);
  ASSERT_EQ(s.command, TaskStep::Command::Follow);
  const JointTrajectory planned = *s.trajectory;
  const Eigen::Isometry3d base = f.lab.arm.base_pose.isometry();
  const rossini_core::Vec3 start_tool = base * f.lab.model.chain().tipPose(planned.position(0.0)).translation();
  // A hand on the path ahead, within the horizon (N = 20 steps of 0.05 s), away from where the robot stands
  // and from the goal (so that a way around exists).
  const rossini_core::Vec3 goal_tool =
      base * f.lab.model.chain().tipPose(planned.position(planned.endTime())).translation();
  std::optional<rossini_core::Vec3> ahead;
  for (double t = 0.05; t < planned.endTime() && !ahead; t += 0.01) {
    const rossini_core::Vec3 tool = base * f.lab.model.chain().tipPose(planned.position(t)).translation();
    if ((tool - start_tool).norm() > 0.15 && (tool - goal_tool).norm() > 0.15) ahead = tool;
  }
  ASSERT_TRUE(ahead) << "no point of the path is 0.15 m from both its ends";
  in.controller.alpha = 1.0;  // moving
  in.human = std::vector<rossini_core::Capsule>{{*ahead, *ahead, 0.03}};
  f.time += 0.05;
  s = f.task.tick(in);
  EXPECT_EQ(s.replan, ReplanKind::Horizon) << s.replanned << " | hold: " << s.hold.value_or("-");
  EXPECT_EQ(s.command, TaskStep::Command::Replace);
  EXPECT_EQ(s.replans, 1);
  EXPECT_NE(s.replanned.find("horizon"), std::string::npos) << s.replanned;

  // The human leaves; the controller holds the robot (alpha = 0) and asks for a new path (beta).
  in.human = std::vector<rossini_core::Capsule>{};
  in.controller.alpha = 0.0;
  in.controller.beta = true;
  f.time += 0.05;
  s = f.task.tick(in);
  EXPECT_EQ(s.replan, ReplanKind::Beta) << s.replanned;
  EXPECT_EQ(s.replans, 2);
  in.controller.beta = false;
  f.time += 0.05;
  s = f.task.tick(in);
  EXPECT_EQ(s.replan, ReplanKind::None);
  EXPECT_EQ(s.command, TaskStep::Command::None);
  EXPECT_EQ(s.replans, 2);
}

// ---- FollowJointTrajectory's core (startPath) and ExecuteTask's configuration (startConfiguration)

namespace {
/// Two points from home: the base joint turns by 0.3 rad in 1 s, then the shoulder by 0.2 rad in 1 s more.
std::vector<Eigen::VectorXd> turnFromHome(const Eigen::VectorXd& home) {
  Eigen::VectorXd a = home, b = home;
  a[0] += 0.3;
  b[0] += 0.3;
  b[1] += 0.2;
  return {a, b};
}
}  // namespace

TEST(TaskExecution, APathIsRefusedPointByPoint) {
  Fixture f;
  const TaskInputs in = f.atRest(f.lab.arm.home);
  const std::vector<Eigen::VectorXd> ok = turnFromHome(f.lab.arm.home);
  auto refused = [&](std::vector<Eigen::VectorXd> points, std::vector<double> times, TaskOutcome outcome,
                     const std::string& text) {
    const TaskStep s = f.task.startPath(points, times, in);
    EXPECT_EQ(s.outcome, outcome) << s.reason;
    EXPECT_NE(s.reason.find(text), std::string::npos) << s.reason;
    EXPECT_EQ(s.command, TaskStep::Command::Clear);
    EXPECT_FALSE(f.task.running());
  };
  refused({}, {}, TaskOutcome::InvalidInput, "no points");
  refused(ok, {1.0}, TaskOutcome::InvalidInput, "2 points and 1 times");
  refused(ok, {1.0, 0.5}, TaskOutcome::InvalidInput, "point 1: time_from_start");
  refused(ok, {1.0, std::nan("")}, TaskOutcome::InvalidInput, "point 1: time_from_start");
  std::vector<Eigen::VectorXd> bad = ok;
  bad[1][2] = std::nan("");
  refused(bad, {1.0, 2.0}, TaskOutcome::InvalidInput, "point 1 is not finite");
  bad = ok;
  bad[0][0] = 100.0;
  refused(bad, {1.0, 2.0}, TaskOutcome::InvalidInput, "point 0 is outside the joint limits");
  bad = ok;
  bad[1] = Eigen::VectorXd::Zero(5);
  refused(bad, {1.0, 2.0}, TaskOutcome::InvalidInput, "point 1 has 5 values");
  bad = ok;
  bad[1][1] = 0.8;  // the upper arm points down into the table
  ASSERT_FALSE(f.supervisor.checkGoal(bad[1]).empty()) << "the test needs a point in collision";
  refused(bad, {1.0, 2.0}, TaskOutcome::NoPlan, "point 1 is in collision with the cell");
  TaskInputs no_joints = in;
  no_joints.controller.q.resize(0);
  const TaskStep s = f.task.startPath(ok, {1.0, 2.0}, no_joints);
  EXPECT_EQ(s.outcome, TaskOutcome::InvalidInput);
  EXPECT_NE(s.reason.find("no usable joint state"), std::string::npos) << s.reason;
}

// The given path is followed as given: its time law lasts as long as the trajectory says (or the time-optimal
// time, if that is longer), and a human on the path or a beta request do not replan it (the scaling and the stop,
// in the controller, keep him safe).
TEST(TaskExecution, APathIsFollowedWithoutReplanning) {
  Fixture f;
  TaskInputs in = f.atRest(f.lab.arm.home);
  const std::vector<Eigen::VectorXd> points = turnFromHome(f.lab.arm.home);
  TaskStep s = f.task.startPath(points, {0.0, 0.0}, in);
  ASSERT_EQ(s.outcome, TaskOutcome::Running) << s.reason;
  ASSERT_EQ(s.command, TaskStep::Command::Follow);
  const double fastest = s.trajectory->endTime();
  ASSERT_FALSE(f.task
                   .tick([&] {
                     TaskInputs p = in;
                     p.preempt_requested = true;
                     return p;
                   }())
                   .outcome == TaskOutcome::Running);

  s = f.task.startPath(points, {0.01, 0.02}, in);
  ASSERT_EQ(s.outcome, TaskOutcome::Running) << s.reason;
  EXPECT_NEAR(s.trajectory->endTime(), fastest, 1e-9) << "faster than the limits: the time-optimal law";
  f.task.tick([&] {
    TaskInputs p = in;
    p.preempt_requested = true;
    return p;
  }());
  s = f.task.startPath(points, {1.0, 2.0}, in);
  ASSERT_EQ(s.outcome, TaskOutcome::Running) << s.reason;
  ASSERT_EQ(s.command, TaskStep::Command::Follow);
  const JointTrajectory path = *s.trajectory;
  ASSERT_LT(fastest, 1.5) << "the test needs a trajectory slower than the limits allow";
  EXPECT_NEAR(path.endTime(), 2.0, 0.02) << "the last point's time (the law on a 5 ms grid)";
  EXPECT_LT((path.position(0.0) - f.lab.arm.home).norm(), 1e-9);
  EXPECT_LT((path.position(path.endTime()) - points.back()).norm(), 1e-9);
  // Every configuration of the time law is within the blending deviation (0.05 rad) of the two segments.
  auto toSegments = [&](const Eigen::VectorXd& q) {
    double d = 1e9;
    Eigen::VectorXd from = f.lab.arm.home;
    for (const auto& to : points) {
      const Eigen::VectorXd seg = to - from;
      const double u = std::clamp((q - from).dot(seg) / seg.squaredNorm(), 0.0, 1.0);
      d = std::min(d, (q - (from + u * seg)).norm());
      from = to;
    }
    return d;
  };
  for (double t = 0.0; t <= path.endTime(); t += 0.01) EXPECT_LT(toSegments(path.position(t)), 0.05) << "t " << t;

  const Eigen::Isometry3d base = f.lab.arm.base_pose.isometry();
  const rossini_core::Vec3 ahead =
      base * f.lab.model.chain().tipPose(path.position(0.5 * path.endTime())).translation();
  in.human = std::vector<rossini_core::Capsule>{{ahead, ahead, 0.05}};
  in.controller.alpha = 1.0;
  in.controller.s = 0.1;
  f.time += 0.05;
  s = f.task.tick(in);
  EXPECT_EQ(s.outcome, TaskOutcome::Running) << s.reason;
  EXPECT_EQ(s.command, TaskStep::Command::None) << "a human on the path does not replan it";
  EXPECT_EQ(s.replan, ReplanKind::None);
  in.controller.alpha = 0.0;
  in.controller.beta = true;
  f.time += 0.05;
  s = f.task.tick(in);
  EXPECT_EQ(s.command, TaskStep::Command::None) << "nor does beta";
  EXPECT_EQ(s.replans, 0);
  EXPECT_TRUE(s.feedback);
  in.controller.finished = true;
  s = f.task.tick(in);
  EXPECT_EQ(s.outcome, TaskOutcome::Success) << s.reason;

  // Ending where the robot stands: done at once.
  s = f.task.startPath({f.lab.arm.home}, {1.0}, f.atRest(f.lab.arm.home));
  EXPECT_EQ(s.outcome, TaskOutcome::Success) << s.reason;

  // Out and back (a pick that returns home) ends where it starts, and is followed all the way.
  s = f.task.startPath({f.lab.arm.home, points.back(), f.lab.arm.home}, {0.0, 2.0, 4.0}, f.atRest(f.lab.arm.home));
  ASSERT_EQ(s.outcome, TaskOutcome::Running) << s.reason;
  ASSERT_EQ(s.command, TaskStep::Command::Follow);
  double farthest = 0.0;
  for (double t = 0.0; t <= s.trajectory->endTime(); t += 0.01)
    farthest = std::max(farthest, (s.trajectory->position(t) - f.lab.arm.home).lpNorm<Eigen::Infinity>());
  EXPECT_GT(farthest, (points.back() - f.lab.arm.home).lpNorm<Eigen::Infinity>() - 0.05) << "the turn point";
  EXPECT_NEAR(s.trajectory->endTime(), 4.0, 0.02);
  EXPECT_LT((s.trajectory->position(s.trajectory->endTime()) - f.lab.arm.home).norm(), 1e-9);
}

// A straight segment between two free points that passes through the cell is refused, naming the segment.
TEST(TaskExecution, APathThroughTheCellIsRefused) {
  Fixture f;
  const TaskInputs in = f.atRest(f.lab.arm.home);
  // Search the arm's joints, both ways, for a free configuration past a colliding one (a link swings through the
  // bench on the way).
  std::optional<Eigen::VectorXd> beyond;
  for (int j = 1; j < 4 && !beyond; ++j)
    for (double sign : {1.0, -1.0}) {
      bool collided = false;
      for (double turn = 0.0; turn <= 6.0 && !beyond; turn += 0.05) {
        Eigen::VectorXd q = f.lab.arm.home;
        q[j] += sign * turn;
        if (!f.lab.model.chain().withinLimits(q)) break;
        const bool free = f.supervisor.checkGoal(q).empty();
        collided |= !free;
        if (free && collided) beyond = q;
      }
    }
  const TaskStep s = f.task.startPath({*beyond}, {2.0}, in);
  EXPECT_EQ(s.outcome, TaskOutcome::NoPlan) << s.reason;
  EXPECT_NE(s.reason.find("the path from point 0 to 1 collides"), std::string::npos) << s.reason;
}

TEST(TaskExecution, AConfigurationIsPlannedLikeATaskOfOneGoal) {
  seedPlanner(1);
  Fixture f;
  const TaskInputs in = f.atRest(f.lab.arm.home);
  TaskStep s = f.task.startConfiguration(Eigen::VectorXd::Zero(5), {}, in);
  EXPECT_EQ(s.outcome, TaskOutcome::InvalidInput) << s.reason;
  EXPECT_NE(s.reason.find("5 values"), std::string::npos) << s.reason;
  Eigen::VectorXd q = f.lab.arm.home;
  q[3] = std::nan("");
  s = f.task.startConfiguration(q, {}, in);
  EXPECT_EQ(s.outcome, TaskOutcome::InvalidInput) << s.reason;
  q = f.lab.arm.home;
  q[1] = 0.8;
  s = f.task.startConfiguration(q, {}, in);
  EXPECT_EQ(s.outcome, TaskOutcome::NoPlan) << s.reason;
  EXPECT_NE(s.reason.find("goal 0 of the configuration: the goal is in collision"), std::string::npos) << s.reason;
  q = f.lab.cell.task("4").goals[0];
  s = f.task.startConfiguration(q, {"9"}, in);
  EXPECT_EQ(s.outcome, TaskOutcome::InvalidInput) << "avoid_areas are checked as for a task: " << s.reason;
  s = f.task.startConfiguration(q, {}, in);
  ASSERT_EQ(s.outcome, TaskOutcome::Running) << s.reason;
  ASSERT_EQ(f.task.goals().size(), 1u);
  EXPECT_EQ(f.task.goals()[0], q);
  s = f.task.tick(in);
  EXPECT_EQ(s.command, TaskStep::Command::Follow);
  ASSERT_NE(s.trajectory, nullptr);
  EXPECT_LT((s.trajectory->position(s.trajectory->endTime()) - q).norm(), 1e-6);
}
