#include "rossini_core/description.h"

#include "rossini_core/yaml_field.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>
#include <set>

namespace rossini_core {
namespace fs = std::filesystem;

namespace {

PoseSpec readPose(const Field& f) {
  f.allowKeys({"xyz", "rpy"});
  PoseSpec p;
  p.xyz = f["xyz"].vec3();
  p.rpy = f.has("rpy") ? f["rpy"].vec3() : Vec3::Zero();
  return p;
}

template <typename T, typename GetId>
void requireUniqueIds(const std::vector<T>& items, const Field& where, GetId get) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string id = get(items[i]);
    if (!seen.insert(id).second)
      throw DescriptionError(where.file(), where.key() + "[" + std::to_string(i) + "]", "duplicate id '" + id + "'");
  }
}

/// Checks a configuration against a chain: length and limits. `what` names the field.
void checkConfigurationField(const Field& f, const Eigen::VectorXd& q, const KinematicChain& chain) {
  if (static_cast<std::size_t>(q.size()) != chain.dof())
    f.fail("has " + std::to_string(q.size()) + " values, the robot has " + std::to_string(chain.dof()) + " joints");
  for (std::size_t j = 0; j < chain.dof(); ++j) {
    const auto k = static_cast<Eigen::Index>(j);
    if (q(k) < chain.lowerLimits()(k) - 1e-9 || q(k) > chain.upperLimits()(k) + 1e-9)
      f.fail("joint '" + chain.jointNames()[j] + "' = " + std::to_string(q(k)) + " is outside its limits [" +
             std::to_string(chain.lowerLimits()(k)) + ", " + std::to_string(chain.upperLimits()(k)) + "]");
  }
}

}  // namespace

PoseSpec PoseSpec::fromIsometry(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d r = t.linear();
  if (!t.matrix().allFinite() || !(r.transpose() * r).isIdentity(1e-6) || r.determinant() < 0.0)
    throw std::invalid_argument("PoseSpec::fromIsometry: not a finite rigid transform");
  PoseSpec p;
  p.xyz = t.translation();
  // R = Rz(yaw) Ry(pitch) Rx(roll): r(2,0) = -sin(pitch), |(r(0,0), r(1,0))| = cos(pitch) (atan2, not asin: asin
  // loses half the digits near +-pi/2).
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  if (std::abs(r(2, 0)) < 1.0 - 1e-9) {
    p.rpy = Vec3(std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0)));
  } else {  // gimbal lock: only roll - yaw (or roll + yaw) is defined; take yaw = 0
    p.rpy = Vec3(std::atan2(-r(1, 2), r(1, 1)), pitch, 0.0);
  }
  return p;
}

Eigen::Isometry3d PoseSpec::isometry() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
                   .toRotationMatrix();
  t.translation() = xyz;
  return t;
}

// ------------------------------------------------------------------ robot models

Eigen::VectorXd RobotModel::accelerationLimits() const {
  Eigen::VectorXd a(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t i = 0; i < joints.size(); ++i) a(static_cast<Eigen::Index>(i)) = joints[i].max_acceleration;
  return a;
}

KinematicChain RobotModel::chain() const {
  return urdf_xml.empty() ? KinematicChain::fromUrdfFile(urdf_path, root_link, tip_link, capsules)
                          : KinematicChain::fromUrdfString(urdf_xml, root_link, tip_link, capsules);
}

RobotModel withUrdf(RobotModel model, const std::string& urdf_xml, const std::string& urdf_name,
                    CapsuleSource capsules) {
  model.urdf_xml = urdf_xml;
  model.urdf_name = urdf_name;
  model.capsules = std::move(capsules);
  const KinematicChain chain = [&] {
    try {
      return model.chain();
    } catch (const std::exception& e) {
      throw DescriptionError(urdf_name, "", e.what());
    }
  }();
  std::vector<std::string> names;
  for (const JointSpec& j : model.joints) names.push_back(j.name);
  if (chain.jointNames() != names) {
    std::string want, got;
    for (const auto& n : names) want += (want.empty() ? "" : ", ") + n;
    for (const auto& n : chain.jointNames()) got += (got.empty() ? "" : ", ") + n;
    throw DescriptionError(urdf_name, "",
                           "the chain " + model.root_link + " -> " + model.tip_link + " has the joints [" + got +
                               "], robot model " + model.model + " has [" + want + "]");
  }
  if (!chain.withinLimits(model.home))
    throw DescriptionError(urdf_name, "",
                           "robot model " + model.model + "'s home configuration is outside this URDF's joint limits");
  if (chain.linkCapsules().empty())
    throw DescriptionError(urdf_name, "", "no link capsule: RS4, the shells and the ISO rows would not see the robot");
  return model;
}

std::vector<std::string> robotModelNames(const std::string& description_dir) {
  std::vector<std::string> names;
  const fs::path dir = fs::path(description_dir) / "robots";
  if (!fs::is_directory(dir)) throw DescriptionError(dir.string(), "", "robot model directory does not exist");
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

RobotModel loadRobotModel(const std::string& description_dir, const std::string& model) {
  return loadRobotModelFile((fs::path(description_dir) / "robots" / (model + ".yaml")).string(), description_dir);
}

RobotModel loadRobotModelFile(const std::string& path, const std::string& description_dir) {
  const Field root = loadYamlFile(path);
  root.allowKeys({"model", "description", "urdf", "root_link", "tip_link", "kind", "control", "home", "joints", "base",
                  "sources"});
  RobotModel m;
  m.model = root["model"].str();
  if (fs::path(path).stem() != m.model)
    root["model"].fail("must equal the file name stem '" + fs::path(path).stem().string() + "'");
  m.description = root["description"].str();
  m.urdf_path = (fs::path(description_dir) / root["urdf"].str()).string();
  if (!fs::exists(m.urdf_path)) root["urdf"].fail("URDF file " + m.urdf_path + " does not exist");
  m.root_link = root["root_link"].str();
  m.tip_link = root["tip_link"].str();
  const std::string kind = root["kind"].str();
  if (kind == "arm")
    m.kind = RobotKind::Arm;
  else if (kind == "diff_drive")
    m.kind = RobotKind::DiffDrive;
  else if (kind == "omni")
    m.kind = RobotKind::Omni;
  else
    root["kind"].fail("must be arm, diff_drive or omni (got '" + kind + "')");
  const Field control = root["control"];
  control.allowKeys({"rate", "interface"});
  m.control_rate = control["rate"].positive();
  m.control_interface = control["interface"].str();
  if (m.control_interface != "velocity" && m.control_interface != "position")
    control["interface"].fail("must be velocity or position");
  for (const Field& j : root["joints"].list()) {
    j.allowKeys({"name", "max_acceleration"});
    m.joints.push_back({j["name"].str(), j["max_acceleration"].positive()});
  }
  if (auto s = root.optional("sources")) m.sources = s->strings();
  if (m.kind != RobotKind::Arm) {
    const Field b = root["base"];
    b.allowKeys(
        {"wheel_separation", "max_linear_velocity", "max_angular_velocity", "max_linear_acceleration", "command_rate"});
    BaseSpec base;
    if (m.kind == RobotKind::DiffDrive)
      base.wheel_separation = b["wheel_separation"].positive();
    else if (b.has("wheel_separation"))
      b["wheel_separation"].fail("only a diff_drive base has a wheel separation");
    base.max_linear_velocity = b["max_linear_velocity"].positive();
    base.max_angular_velocity = b["max_angular_velocity"].positive();
    base.max_linear_acceleration = b["max_linear_acceleration"].positive();
    if (b.has("command_rate")) {
      base.command_rate = b["command_rate"].positive();
      if (base.command_rate > m.control_rate)
        b["command_rate"].fail("must not exceed the model's control rate (" + std::to_string(m.control_rate) + " Hz)");
    }
    m.base = base;
  } else if (root.has("base")) {
    root["base"].fail("an arm has no mobile base");
  }

  KinematicChain chain = [&] {
    try {
      return m.chain();
    } catch (const std::exception& e) {
      throw DescriptionError(path, "urdf", e.what());
    }
  }();
  if (chain.dof() != m.joints.size())
    root["joints"].fail("lists " + std::to_string(m.joints.size()) + " joints, the URDF chain " + m.root_link + " -> " +
                        m.tip_link + " has " + std::to_string(chain.dof()));
  for (std::size_t i = 0; i < m.joints.size(); ++i)
    if (m.joints[i].name != chain.jointNames()[i])
      root["joints"].list()[i]["name"].fail("is '" + m.joints[i].name + "', the URDF chain has '" +
                                            chain.jointNames()[i] + "' at this position");
  m.home = root["home"].vector();
  checkConfigurationField(root["home"], m.home, chain);
  return m;
}

// ------------------------------------------------------------------ human model

std::size_t HumanModel::jointIndex(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i] == name) return i;
  throw std::out_of_range("human joint '" + name + "' is not in the human model");
}

std::vector<Capsule> HumanModel::capsulesAt(const std::vector<Vec3>& joint_positions) const {
  if (joint_positions.size() != joints.size())
    throw std::invalid_argument("human model: expected " + std::to_string(joints.size()) + " joint positions, got " +
                                std::to_string(joint_positions.size()));
  std::vector<Capsule> out;
  out.reserve(capsules.size());
  for (const auto& c : capsules)
    out.push_back({joint_positions[jointIndex(c.a)], joint_positions[jointIndex(c.b)], c.radius});
  return out;
}

std::vector<Vec3> HumanModel::neutralPositions(const Eigen::Isometry3d& pose) const {
  std::vector<Vec3> out;
  for (const auto& j : joints) out.push_back(pose * neutral.at(j));
  return out;
}

HumanModel loadHumanModel(const std::string& path) {
  const Field root = loadYamlFile(path);
  root.allowKeys({"joints", "neutral", "capsules", "sources"});
  HumanModel h;
  h.joints = root["joints"].strings();
  std::set<std::string> names(h.joints.begin(), h.joints.end());
  if (names.size() != h.joints.size()) root["joints"].fail("joint names must be unique");
  const Field neutral = root["neutral"];
  for (const auto& [name, f] : neutral.entries()) {
    if (!names.count(name)) f.fail("is not one of the joints");
    h.neutral[name] = f.vec3();
  }
  for (const auto& j : h.joints)
    if (!h.neutral.count(j)) neutral.fail("has no position for joint '" + j + "'");
  const Field caps = root["capsules"];
  for (const Field& c : caps.list()) {
    c.allowKeys({"name", "a", "b", "radius"});
    HumanCapsuleSpec s{c["name"].str(), c["a"].str(), c["b"].str(), c["radius"].positive()};
    if (!names.count(s.a)) c["a"].fail("unknown joint '" + s.a + "'");
    if (!names.count(s.b)) c["b"].fail("unknown joint '" + s.b + "'");
    h.capsules.push_back(s);
  }
  requireUniqueIds(h.capsules, caps, [](const HumanCapsuleSpec& c) { return c.name; });
  if (auto s = root.optional("sources")) h.sources = s->strings();
  return h;
}

// ------------------------------------------------------------------ cells

bool Aabb::contains(const Vec3& p, double margin) const {
  return (p.array() >= min.array() - margin).all() && (p.array() <= max.array() + margin).all();
}

Eigen::Isometry3d CameraSpec::opticalPose() const {
  const Vec3 z = (look_at - position).normalized();
  Vec3 up = Vec3::UnitZ();
  if (std::abs(z.dot(up)) > 0.999) up = Vec3::UnitX();
  const Vec3 x = z.cross(up).normalized();  // image right
  const Vec3 y = z.cross(x);                // image down
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = y;
  t.linear().col(2) = z;
  t.translation() = position;
  return t;
}

double CameraSpec::focalLength() const { return (width / 2.0) / std::tan(horizontal_fov / 2.0); }

const SsmParameters& CellDescription::requireSafety(const std::string& who) const {
  if (!safety)
    throw std::runtime_error(file + ": no 'safety' section: " + who +
                             " needs the cell's ISO/TS 15066 values (max_deceleration [m/s^2], reaction_time [s], "
                             "intrusion_distance, human_position_uncertainty, robot_position_uncertainty [m])");
  return *safety;
}

const RobotInstance& CellDescription::robot(const std::string& n) const {
  for (const auto& r : robots)
    if (r.name == n) return r;
  throw std::out_of_range(file + ": no robot named '" + n + "'");
}
const AreaSpec& CellDescription::area(const std::string& id) const {
  for (const auto& a : areas)
    if (a.id == id) return a;
  throw std::out_of_range(file + ": no area with id '" + id + "'");
}
const TaskGoalsSpec& CellDescription::task(const std::string& id) const {
  for (const auto& t : tasks)
    if (t.task == id) return t;
  throw std::out_of_range(file + ": no task '" + id + "' in the task database");
}
std::vector<std::string> CellDescription::areasContaining(const Vec3& p) const {
  std::vector<std::string> ids;
  for (const auto& a : areas)
    if (a.box.contains(p)) ids.push_back(a.id);
  return ids;
}

BoxLimits boxLimits(const RobotModel& model, const KinematicChain& chain) {
  BoxLimits b{chain.velocityLimits(), model.accelerationLimits()};
  if (model.kind == RobotKind::Omni && model.base && b.velocity.size() >= 2) {
    const double v = model.base->max_linear_velocity / std::sqrt(2.0),
                 a = model.base->max_linear_acceleration / std::sqrt(2.0);
    for (Eigen::Index j = 0; j < 2; ++j) {
      b.velocity(j) = std::min(b.velocity(j), v);
      b.acceleration(j) = std::min(b.acceleration(j), a);
    }
  }
  return b;
}

SsmParameters ssmForBase(const SsmParameters& ssm, const RobotModel& model) {
  if (!model.base || model.base->command_rate <= 0.0) return ssm;
  return ssmForCommandPeriod(ssm, model.base->commandPeriod());
}

CellDescription withoutStaticGeometry(CellDescription cell, const std::vector<std::string>& ids) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (std::find(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(i), ids[i]) != ids.begin() + i)
      throw std::invalid_argument(cell.file + ": static geometry '" + ids[i] + "' is listed twice for removal");
    const auto it = std::find_if(cell.static_geometry.begin(), cell.static_geometry.end(),
                                 [&](const GeometrySpec& g) { return g.id == ids[i]; });
    if (it == cell.static_geometry.end())
      throw std::invalid_argument(cell.file + ": no static geometry '" + ids[i] + "' to remove");
    cell.static_geometry.erase(it);
  }
  return cell;
}

namespace {

/// The `safety:` section: every value of eq. 3.4 given, with its unit in the key's documentation (no defaults: a
/// safety value left out is an error, not a preset).
SsmParameters loadSafety(const Field& f) {
  f.allowKeys({"max_deceleration", "reaction_time", "intrusion_distance", "human_position_uncertainty",
               "robot_position_uncertainty"});
  SsmParameters p;
  p.max_deceleration = f["max_deceleration"].positive();                         // [m/s^2], the absolute value of a_max
  p.reaction_time = f["reaction_time"].nonNegative();                            // [s]
  p.intrusion_distance = f["intrusion_distance"].nonNegative();                  // C [m]
  p.human_position_uncertainty = f["human_position_uncertainty"].nonNegative();  // Z_d [m]
  p.robot_position_uncertainty = f["robot_position_uncertainty"].nonNegative();  // Z_r [m]
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    f.fail(e.what());
  }
  return p;
}

}  // namespace

CellDescription loadCell(const std::string& path, const std::string& description_dir) {
  const Field root = loadYamlFile(path);
  root.allowKeys({"cell", "safety", "robots", "static_geometry", "areas", "cameras", "objects", "tasks"});
  CellDescription c;
  c.file = path;

  const Field cell = root["cell"];
  cell.allowKeys({"name", "description", "frame", "bounds"});
  c.name = cell["name"].str();
  if (fs::path(path).stem() != c.name)
    cell["name"].fail("must equal the file name stem '" + fs::path(path).stem().string() + "'");
  c.description = cell["description"].str();
  c.frame = cell["frame"].str();
  // A TF frame name: letters, digits, '_' and '/' (not leading; tf2 refuses a leading slash).
  if (c.frame.empty() || c.frame.front() == '/' ||
      c.frame.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_/") !=
          std::string::npos)
    cell["frame"].fail("must be a TF frame name (letters, digits, '_', '/', not starting with '/')");
  const Field bounds = cell["bounds"];
  bounds.allowKeys({"min", "max"});
  c.bounds = {bounds["min"].vec3(), bounds["max"].vec3()};
  if (!(c.bounds.min.array() < c.bounds.max.array()).all()) bounds.fail("min must be below max on every axis");
  if (const auto safety = root.optional("safety")) c.safety = loadSafety(*safety);

  // Robots, with their chains for checking configurations.
  std::map<std::string, KinematicChain> chains;
  const Field robots = root["robots"];
  if (robots.list().empty()) robots.fail("a cell needs at least one robot");
  static const std::regex kName("[a-z0-9_]+");
  for (const Field& r : robots.list()) {
    r.allowKeys({"name", "model", "base_pose", "home"});
    RobotInstance ri;
    ri.name = r["name"].str();
    if (!std::regex_match(ri.name, kName)) r["name"].fail("must match [a-z0-9_]+ (it is a TF prefix)");
    ri.model = r["model"].str();
    RobotModel model;
    try {
      model = loadRobotModel(description_dir, ri.model);
    } catch (const DescriptionError& e) {
      r["model"].fail("robot model '" + ri.model + "' cannot be loaded: " + e.what());
    }
    ri.base_pose = readPose(r["base_pose"]);
    if (!c.bounds.contains(ri.base_pose.xyz)) r["base_pose"].fail("is outside the cell bounds");
    chains.emplace(ri.name, model.chain());
    ri.home = model.home;
    if (auto h = r.optional("home")) {
      ri.home = h->vector();
      checkConfigurationField(*h, ri.home, chains.at(ri.name));
    }
    c.robots.push_back(ri);
  }
  requireUniqueIds(c.robots, robots, [](const RobotInstance& r) { return r.name; });

  if (auto geo = root.optional("static_geometry")) {
    for (const Field& g : geo->list()) {
      GeometrySpec s;
      s.id = g["id"].id();
      const std::string type = g["type"].str();
      if (type == "box") {
        g.allowKeys({"id", "type", "size", "pose"});
        s.type = GeometrySpec::Type::Box;
        s.size = g["size"].vec3();
        if ((s.size.array() <= 0.0).any()) g["size"].fail("every extent must be > 0");
      } else if (type == "cylinder") {
        g.allowKeys({"id", "type", "radius", "length", "pose"});
        s.type = GeometrySpec::Type::Cylinder;
        s.radius = g["radius"].positive();
        s.length = g["length"].positive();
      } else {
        g["type"].fail("must be box or cylinder (got '" + type + "')");
      }
      s.pose = readPose(g["pose"]);
      c.static_geometry.push_back(s);
    }
    requireUniqueIds(c.static_geometry, *geo, [](const GeometrySpec& s) { return s.id; });
  }

  const Field areas = root["areas"];
  for (const Field& a : areas.list()) {
    a.allowKeys({"id", "name", "access", "min", "max"});
    AreaSpec s;
    s.id = a["id"].id();
    s.name = a["name"].str();
    const std::string access = a["access"].str();
    if (access == "shared")
      s.access = AreaSpec::Access::Shared;
    else if (access == "robot_only")
      s.access = AreaSpec::Access::RobotOnly;
    else if (access == "human_only")
      s.access = AreaSpec::Access::HumanOnly;
    else
      a["access"].fail("must be shared, robot_only or human_only (got '" + access + "')");
    s.box = {a["min"].vec3(), a["max"].vec3()};
    if (!(s.box.min.array() < s.box.max.array()).all()) a.fail("min must be below max on every axis");
    if (!c.bounds.contains(s.box.min, 1e-9) || !c.bounds.contains(s.box.max, 1e-9))
      a.fail("the area is not inside the cell bounds");
    c.areas.push_back(s);
  }
  requireUniqueIds(c.areas, areas, [](const AreaSpec& a) { return a.id; });

  const Field cameras = root["cameras"];
  for (const Field& f : cameras.list()) {
    f.allowKeys({"name", "position", "look_at", "width", "height", "horizontal_fov", "rate", "min_range", "max_range"});
    CameraSpec s;
    s.name = f["name"].str();
    if (!std::regex_match(s.name, kName)) f["name"].fail("must match [a-z0-9_]+ (it is a frame and topic name)");
    s.position = f["position"].vec3();
    s.look_at = f["look_at"].vec3();
    if ((s.look_at - s.position).norm() < 1e-6) f["look_at"].fail("must differ from position");
    s.width = f["width"].integer();
    s.height = f["height"].integer();
    if (s.width <= 0) f["width"].fail("must be > 0");
    if (s.height <= 0) f["height"].fail("must be > 0");
    s.horizontal_fov = f["horizontal_fov"].positive();
    if (s.horizontal_fov >= M_PI) f["horizontal_fov"].fail("must be below pi rad");
    s.rate = f["rate"].positive();
    s.min_range = f["min_range"].nonNegative();
    s.max_range = f["max_range"].positive();
    if (s.max_range <= s.min_range) f["max_range"].fail("must be above min_range");
    if (!c.bounds.contains(s.position, 1e-9)) f["position"].fail("is outside the cell bounds");
    c.cameras.push_back(s);
  }
  requireUniqueIds(c.cameras, cameras, [](const CameraSpec& s) { return s.name; });

  auto requireArea = [&c](const Field& f, const std::string& id) {
    for (const auto& a : c.areas)
      if (a.id == id) return;
    f.fail("area '" + id + "' is not defined in areas");
  };

  if (auto objects = root.optional("objects")) {
    for (const Field& f : objects->list()) {
      f.allowKeys({"id", "type", "size", "pose", "area"});
      ObjectSpec s;
      s.id = f["id"].id();
      s.type = f["type"].str();
      s.size = f["size"].vec3();
      if ((s.size.array() <= 0.0).any()) f["size"].fail("every extent must be > 0");
      s.pose = readPose(f["pose"]);
      if (auto a = f.optional("area")) {
        s.area = a->id();
        requireArea(*a, s.area);
      }
      c.objects.push_back(s);
    }
    requireUniqueIds(c.objects, *objects, [](const ObjectSpec& s) { return s.id; });
  }

  const Field tasks = root["tasks"];
  for (const Field& f : tasks.list()) {
    f.allowKeys({"task", "robot", "area", "robot_capable", "goals", "human_location"});
    TaskGoalsSpec s;
    s.task = f["task"].id();
    s.robot = f["robot"].str();
    if (!chains.count(s.robot)) f["robot"].fail("no robot named '" + s.robot + "' in robots");
    s.area = f["area"].id();
    requireArea(f["area"], s.area);
    if (auto rc = f.optional("robot_capable")) s.robot_capable = rc->boolean();
    const Field goals = f["goals"];
    for (const Field& g : goals.list()) {
      s.goals.push_back(g.vector());
      checkConfigurationField(g, s.goals.back(), chains.at(s.robot));
    }
    if (s.robot_capable && s.goals.empty()) goals.fail("a robot-capable task needs at least one goal configuration");
    if (!s.robot_capable && !s.goals.empty()) goals.fail("must be empty when robot_capable is false");
    s.human_location = f["human_location"].vec3();
    if (!c.bounds.contains(s.human_location)) f["human_location"].fail("is outside the cell bounds");
    c.tasks.push_back(s);
  }
  requireUniqueIds(c.tasks, tasks, [](const TaskGoalsSpec& t) { return t.task; });
  return c;
}

}  // namespace rossini_core
