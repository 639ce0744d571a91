/// goal_cycler: drives a simulated robot back and forth through a list of joint configurations with
/// position commands (for demos, and for the PRBT experiment of section 3.5 before the execution layer
/// exists). It keeps publishing the current target at ~command_rate so that the simulator's watchdog
/// stays quiet, and moves on to the next target once /joint_states is within ~tolerance of it for ~dwell
/// seconds. Targets come from ~goals (a list of lists, [rad]) or from the goals of the cell tasks ~tasks.
#include <rossini_core/description.h>

#include <ros/package.h>
#include <ros/ros.h>
#include <rossini_ros/node_main.h>
#include <rossini_ros/topics.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>

#include <map>
#include <stdexcept>

namespace {

struct Params {
  std::string cell_file, robot, description_dir;
  std::vector<std::vector<double>> goals;
  double command_rate = 50.0;  ///< [Hz]
  double tolerance = 0.01;     ///< [rad] max joint error to count a target as reached
  double dwell = 1.0;          ///< [s] time spent at a reached target
};

Params readParameters(const ros::NodeHandle& pnh) {
  Params p;
  if (!pnh.getParam("cell_file", p.cell_file)) throw std::runtime_error("required parameter ~cell_file is missing");
  if (!pnh.getParam("robot", p.robot)) throw std::runtime_error("required parameter ~robot is missing");
  p.description_dir = ros::package::getPath("rossini_description");
  pnh.param("description_dir", p.description_dir, p.description_dir);
  pnh.param("command_rate", p.command_rate, p.command_rate);
  pnh.param("tolerance", p.tolerance, p.tolerance);
  pnh.param("dwell", p.dwell, p.dwell);
  const rossini_core::CellDescription cell = rossini_core::loadCell(p.cell_file, p.description_dir);
  XmlRpc::XmlRpcValue v;
  if (pnh.getParam("goals", v)) {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeArray)
      throw std::runtime_error("parameter ~goals must be a list of lists");
    for (int i = 0; i < v.size(); ++i) {
      std::vector<double> g;
      for (int j = 0; j < v[i].size(); ++j)
        g.push_back(v[i][j].getType() == XmlRpc::XmlRpcValue::TypeInt ? double(int(v[i][j])) : double(v[i][j]));
      p.goals.push_back(g);
    }
  } else {
    std::vector<std::string> tasks;
    if (!pnh.getParam("tasks", v) || v.getType() != XmlRpc::XmlRpcValue::TypeArray)
      throw std::runtime_error("give parameter ~goals (a list of configurations) or ~tasks (a list of cell task ids)");
    for (int i = 0; i < v.size(); ++i)
      tasks.push_back(v[i].getType() == XmlRpc::XmlRpcValue::TypeInt ? std::to_string(int(v[i])) : std::string(v[i]));
    for (const auto& t : tasks)
      for (const auto& g : cell.task(t).goals) p.goals.emplace_back(g.data(), g.data() + g.size());
  }
  if (p.goals.size() < 2) throw std::runtime_error("goal_cycler needs at least two goal configurations");
  const auto chain = rossini_core::loadRobotModel(p.description_dir, cell.robot(p.robot).model).chain();
  for (std::size_t i = 0; i < p.goals.size(); ++i) {
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(p.goals[i].data(), Eigen::Index(p.goals[i].size()));
    if (!chain.withinLimits(q))
      throw std::runtime_error("goal " + std::to_string(i) +
                               " has the wrong length or is outside the joint limits of " + p.robot);
  }
  return p;
}

class GoalCycler {
 public:
  GoalCycler(ros::NodeHandle nh, ros::NodeHandle pnh) : params_(readParameters(pnh)) {
    const auto model = rossini_core::loadRobotModel(
        params_.description_dir,
        rossini_core::loadCell(params_.cell_file, params_.description_dir).robot(params_.robot).model);
    joint_names_ = model.chain().jointNames();
    pub_ = nh.advertise<std_msgs::Float64MultiArray>(rossini_ros::topics::positionCommand(params_.robot), 1);
    sub_ = nh.subscribe(rossini_ros::topics::kJointStates, 10, &GoalCycler::onJointStates, this);
    timer_ = nh.createTimer(ros::Duration(1.0 / params_.command_rate), &GoalCycler::tick, this);
  }

 private:
  void onJointStates(const sensor_msgs::JointState& js) {
    for (std::size_t i = 0; i < js.name.size() && i < js.position.size(); ++i) position_[js.name[i]] = js.position[i];
  }

  void tick(const ros::TimerEvent&) {
    const auto& goal = params_.goals[index_];
    double error = 0.0;
    bool known = true;
    for (std::size_t j = 0; j < joint_names_.size(); ++j) {
      auto it = position_.find(joint_names_[j]);
      if (it == position_.end())
        known = false;
      else
        error = std::max(error, std::abs(it->second - goal[j]));
    }
    if (known && error <= params_.tolerance) {
      if (reached_.isZero()) reached_ = ros::Time::now();
      if ((ros::Time::now() - reached_).toSec() >= params_.dwell) {
        index_ = (index_ + 1) % params_.goals.size();
        reached_ = ros::Time();
        ROS_INFO("goal_cycler: %s heads for goal %zu", params_.robot.c_str(), index_);
      }
    } else {
      reached_ = ros::Time();
    }
    std_msgs::Float64MultiArray cmd;
    cmd.data = params_.goals[index_];
    pub_.publish(cmd);
  }

  Params params_;
  std::vector<std::string> joint_names_;
  std::map<std::string, double> position_;
  std::size_t index_ = 0;
  ros::Time reached_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
  ros::Timer timer_;
};

}  // namespace

int main(int argc, char** argv) { return rossini_ros::spinNode<GoalCycler>(argc, argv, "goal_cycler"); }
