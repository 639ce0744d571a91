/// @file description.h
/// Loaders for rossini_description: robot models (robots/<model>.yaml + URDF), the human capsule
/// skeleton (human/human.yaml) and cells (cells/<cell>.yaml). Every loader validates its input and
/// throws DescriptionError with a message "<file>: <key>: <reason>".
/// Units: [m], [rad], [s]; every pose is in the cell's `world` frame unless stated otherwise.
#pragma once

#include "rossini_core/geometry.h"
#include "rossini_core/kinematics.h"
#include "rossini_core/ssm.h"
#include "rossini_core/yaml_field.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rossini_core {

/// A pose given as translation [m] and roll-pitch-yaw [rad] (URDF convention: R = Rz(y) Ry(p) Rx(r)).
struct PoseSpec {
  Vec3 xyz = Vec3::Zero();
  Vec3 rpy = Vec3::Zero();
  Eigen::Isometry3d isometry() const;
  /// The pose of a rigid transform (e.g. from TF): rpy the fixed-axis angles that isometry() turns back into it,
  /// pitch in [-pi/2, pi/2]. @throws std::invalid_argument for a non-finite or non-rigid transform.
  static PoseSpec fromIsometry(const Eigen::Isometry3d& t);
};

// ------------------------------------------------------------------ robot models

enum class RobotKind { Arm, DiffDrive, Omni };

struct JointSpec {
  std::string name;
  double max_acceleration = 0.0;  ///< [rad/s^2] or [m/s^2]
};

/// Mobile base limits (diff_drive / omni only).
struct BaseSpec {
  double wheel_separation = 0.0;         ///< [m] diff_drive only
  double max_linear_velocity = 0.0;      ///< [m/s]
  double max_angular_velocity = 0.0;     ///< [rad/s]
  double max_linear_acceleration = 0.0;  ///< [m/s^2]
  /// [Hz] the base takes a new velocity command at this rate, holding each until the next (the MPO-500 at 50 Hz
  /// under a 500 Hz arm, thesis 6.1.4); 0: every control cycle of the model
  double command_rate = 0.0;
  /// [s] 1 / command_rate, 0 when the base follows every control cycle
  double commandPeriod() const { return command_rate > 0.0 ? 1.0 / command_rate : 0.0; }
};

/// robots/<model>.yaml. Position and velocity limits live in the URDF (single source of truth);
/// acceleration limits, rates and the home configuration live here.
struct RobotModel {
  std::string model;
  std::string description;
  std::string urdf_path;  ///< absolute path of the URDF
  /// A URDF document used instead of urdf_path (a cell's own robot_description, set by withUrdf()); empty: the file
  std::string urdf_xml;
  std::string urdf_name;   ///< where urdf_xml came from, for the errors (e.g. the parameter's name)
  CapsuleSource capsules;  ///< where the link capsules come from (rossini_description's: Named)
  std::string root_link;
  std::string tip_link;
  RobotKind kind = RobotKind::Arm;
  double control_rate = 0.0;      ///< [Hz]
  std::string control_interface;  ///< "velocity" | "position"
  Eigen::VectorXd home;           ///< one value per chain joint
  std::vector<JointSpec> joints;  ///< chain order
  std::optional<BaseSpec> base;
  std::vector<std::string> sources;

  /// Acceleration limits [rad/s^2 | m/s^2] in chain order.
  Eigen::VectorXd accelerationLimits() const;
  /// Builds the kinematic chain of the URDF (urdf_xml, else the file) from root_link to tip_link.
  KinematicChain chain() const;
};

/// `model` on a cell's own URDF (a user's robot_description) instead of rossini_description's file: the chain
/// root_link -> tip_link of `urdf_xml` must have the model's joints in the model's order and hold its home within its
/// limits; its capsules come from `capsules`. The rest of the model (accelerations, rates, home, base) stays the
/// robots/<model>.yaml's. Throws DescriptionError naming `urdf_name` and what does not fit.
RobotModel withUrdf(RobotModel model, const std::string& urdf_xml, const std::string& urdf_name,
                    CapsuleSource capsules);

/// Loads robots/<model>.yaml from a description directory and checks it against its URDF (joint names
/// and order, home within limits, positive accelerations).
RobotModel loadRobotModel(const std::string& description_dir, const std::string& model);
/// Loads a robot model file by path; the URDF path inside is relative to description_dir.
RobotModel loadRobotModelFile(const std::string& path, const std::string& description_dir);
/// Model names available (robots/*.yaml stems), sorted.
std::vector<std::string> robotModelNames(const std::string& description_dir);

// ------------------------------------------------------------------ human model

struct HumanCapsuleSpec {
  std::string name;     ///< limb name, e.g. "l_forearm"
  std::string a, b;     ///< joint names at the segment ends
  double radius = 0.0;  ///< [m]
};

/// human/human.yaml: a capsule skeleton with named joints.
struct HumanModel {
  std::vector<std::string> joints;
  std::map<std::string, Vec3>
      neutral;  ///< [m] neutral standing pose in the human's own frame (feet at z = 0, facing +x)
  std::vector<HumanCapsuleSpec> capsules;
  std::vector<std::string> sources;

  /// Index of a joint; throws std::out_of_range naming it.
  std::size_t jointIndex(const std::string& name) const;
  /// Capsules for joint positions given in the order of `joints` (same frame as the positions).
  std::vector<Capsule> capsulesAt(const std::vector<Vec3>& joint_positions) const;
  /// Neutral joint positions in the order of `joints`, transformed by `pose`.
  std::vector<Vec3> neutralPositions(const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity()) const;
};

HumanModel loadHumanModel(const std::string& path);

// ------------------------------------------------------------------ cells

struct Aabb {
  Vec3 min = Vec3::Zero();  ///< [m]
  Vec3 max = Vec3::Zero();  ///< [m]
  bool contains(const Vec3& p, double margin = 0.0) const;
};

struct RobotInstance {
  std::string name;      ///< instance name; TF prefix ("arm/base_link")
  std::string model;     ///< robots/<model>.yaml
  PoseSpec base_pose;    ///< pose of the model's root link in the cell frame (from TF with ~robot_base_from_tf)
  Eigen::VectorXd home;  ///< the instance's home (the model's unless the cell overrides it)
};

struct GeometrySpec {
  enum class Type { Box, Cylinder };
  std::string id;
  Type type = Type::Box;
  Vec3 size = Vec3::Zero();  ///< [m] box full extents
  double radius = 0.0;       ///< [m] cylinder
  double length = 0.0;       ///< [m] cylinder, along local z
  PoseSpec pose;             ///< centre pose in `world`
};

struct AreaSpec {
  enum class Access { Shared, RobotOnly, HumanOnly };
  std::string id;
  std::string name;
  Access access = Access::Shared;
  Aabb box;  ///< [m] axis-aligned in `world`
};

struct CameraSpec {
  std::string name;
  Vec3 position = Vec3::Zero();  ///< [m] optical centre in `world`
  Vec3 look_at = Vec3::Zero();   ///< [m] a point on the optical axis
  int width = 0, height = 0;     ///< [px]
  double horizontal_fov = 0.0;   ///< [rad]
  double rate = 0.0;             ///< [Hz]
  double min_range = 0.0;        ///< [m]
  double max_range = 0.0;        ///< [m]
  /// Pose of the optical frame in `world` (REP 103 optical convention: z forward, x right, y down;
  /// "up" is world +z unless the camera looks straight down, then world +x is "up" in the image).
  Eigen::Isometry3d opticalPose() const;
  /// Focal length [px] from the horizontal field of view.
  double focalLength() const;
};

struct ObjectSpec {
  std::string id;
  std::string type;
  Vec3 size = Vec3::Zero();  ///< [m] full extents
  PoseSpec pose;
  std::string area;  ///< may be empty
};

/// An entry of the task -> goal database (section 4.2.3).
struct TaskGoalsSpec {
  std::string task;   ///< the job's task id
  std::string robot;  ///< robot instance name
  std::string area;   ///< area id
  bool robot_capable = true;
  std::vector<Eigen::VectorXd> goals;  ///< ordered goal configurations (empty iff !robot_capable)
  Vec3 human_location = Vec3::Zero();  ///< [m] where the human works when doing this task
};

struct CellDescription {
  std::string file;
  std::string name;
  std::string description;
  std::string frame;  ///< the cell frame (TF name, e.g. "world"): every pose of the cell is in it
  Aabb bounds;        ///< monitored volume
  std::vector<RobotInstance> robots;
  std::vector<GeometrySpec> static_geometry;
  std::vector<AreaSpec> areas;
  std::vector<CameraSpec> cameras;
  std::vector<ObjectSpec> objects;
  std::vector<TaskGoalsSpec> tasks;
  /// The cell's ISO/TS 15066 speed and separation monitoring values (the `safety:` section, eq. 3.4: a_max, T_r, C,
  /// Z_d, Z_r with their units): the one source of them for RS4, the execution layer, the planners and the
  /// ground-truth check. nullopt: the file has no such section (a cell for the simulator or the snapshots only).
  std::optional<SsmParameters> safety;

  /// `safety`; throws std::runtime_error naming the file when it has none (`who` needs it).
  const SsmParameters& requireSafety(const std::string& who) const;
  const RobotInstance& robot(const std::string& name) const;  ///< throws std::out_of_range naming it
  const AreaSpec& area(const std::string& id) const;          ///< throws std::out_of_range naming it
  const TaskGoalsSpec& task(const std::string& id) const;     ///< throws std::out_of_range naming it
  /// Ids of the areas containing p.
  std::vector<std::string> areasContaining(const Vec3& p) const;
};

/// Loads and validates a cell file. Robot models are loaded from description_dir to check goal vector
/// lengths and joint limits. Unknown keys, missing keys, duplicate ids, dangling references, points
/// outside the bounds, out-of-limit goals and a safety section with a missing or out-of-range value are errors.
CellDescription loadCell(const std::string& path, const std::string& description_dir);

/// Per-joint limits whose box keeps a robot within all its limits.
struct BoxLimits {
  Eigen::VectorXd velocity;      ///< [m/s | rad/s]
  Eigen::VectorXd acceleration;  ///< [m/s^2 | rad/s^2]
};
/// The chain's velocity and the model's acceleration limits, with an omnidirectional base's x and y (the first two
/// chain joints) each at most its norm bounds / sqrt(2): the base (and rossini_sim::RobotSimulator) bounds the norm
/// of its linear velocity and acceleration, which a box of the norm per axis exceeds along a diagonal (by sqrt(2)).
/// Every planner and controller of a model takes its box from here (chapter 3's execution layer and section 6.1's
/// predictable planner on the same MPO-500).
BoxLimits boxLimits(const RobotModel& model, const KinematicChain& chain);

/// The ISO/TS 15066 parameters for a robot whose base takes its commands more slowly than the arm: T_r at least the
/// base's command period (ssmForCommandPeriod), since a base holding its last command for that long reacts no
/// sooner to a new speed limit. Unchanged for an arm or a base that follows every control cycle.
SsmParameters ssmForBase(const SsmParameters& ssm, const RobotModel& model);

/// The cell without the static geometry whose ids are listed (the thesis removed section 6.1.4's obstacles for the
/// Table 6.1 comparison). Throws std::invalid_argument naming an id the cell does not have, so that a typo cannot
/// leave an obstacle in place unnoticed, or a repeated id.
CellDescription withoutStaticGeometry(CellDescription cell, const std::vector<std::string>& ids);

}  // namespace rossini_core
