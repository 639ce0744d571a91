// hmi: the human's keyboard interface to the scheduler (section 2.7 used "a simple HMI that sends the
// desired signals through the computer keyboard").
//   rosrun rossini_cognitive hmi done [TASK] | delegate TASK | reassign TASK
// Publishes a rossini_msgs/HumanCommand and waits (up to --timeout seconds of wall time) for the
// scheduler's answer on the task events: exit 0 accepted, 1 refused (the reason is printed), 3 no answer.
#include <ros/ros.h>
#include <rossini_msgs/HumanCommand.h>
#include <rossini_msgs/TaskEvent.h>
#include <rossini_ros/topics.h>

#include <iostream>

namespace topics = rossini_ros::topics;

int main(int argc, char** argv) {
  ros::init(argc, argv, "hmi", ros::init_options::AnonymousName);
  std::vector<std::string> args;
  double timeout = 3.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--timeout" && i + 1 < argc)
      timeout = std::atof(argv[++i]);
    else
      args.push_back(a);
  }
  auto usage = [] {
    std::cerr << "usage: hmi done [TASK] | delegate TASK | reassign TASK [--timeout SECONDS]\n";
    return 2;
  };
  if (args.empty()) return usage();
  rossini_msgs::HumanCommand cmd;
  if (args[0] == "done" && args.size() <= 2) {
    cmd.command = rossini_msgs::HumanCommand::DONE;
    if (args.size() == 2) cmd.task_id = args[1];
  } else if ((args[0] == "delegate" || args[0] == "reassign") && args.size() == 2) {
    cmd.command = args[0] == "delegate" ? rossini_msgs::HumanCommand::DELEGATE : rossini_msgs::HumanCommand::REASSIGN;
    cmd.task_id = args[1];
  } else {
    return usage();
  }
  ros::NodeHandle nh;
  int answer = -1;
  std::string detail;
  ros::Subscriber sub =
      nh.subscribe<rossini_msgs::TaskEvent>(topics::kTaskEvents, 20, [&](const rossini_msgs::TaskEvent::ConstPtr& e) {
        if (answer >= 0 || e->header.stamp < cmd.header.stamp) return;
        if (e->event == rossini_msgs::TaskEvent::REFUSED) {
          answer = 1;
          detail = e->detail;
        } else if ((e->event == rossini_msgs::TaskEvent::REASSIGNED && e->task_id == cmd.task_id) ||
                   (cmd.command == rossini_msgs::HumanCommand::DONE && e->event == rossini_msgs::TaskEvent::SUCCEEDED &&
                    e->agent == rossini_msgs::TaskEvent::AGENT_HUMAN)) {
          answer = 0;
          detail = e->detail;
        }
      });
  ros::Publisher pub = nh.advertise<rossini_msgs::HumanCommand>(topics::kHumanCommand, 1);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && (pub.getNumSubscribers() == 0 || sub.getNumPublishers() == 0) && ros::WallTime::now() < deadline)
    ros::WallDuration(0.02).sleep();
  if (pub.getNumSubscribers() == 0 || sub.getNumPublishers() == 0) {
    std::cerr << "hmi: no scheduler listens on " << topics::kHumanCommand << "\n";
    return 3;
  }
  cmd.header.stamp = ros::Time::now();
  pub.publish(cmd);
  while (ros::ok() && answer < 0 && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  if (answer < 0) {
    std::cerr << "hmi: no answer from the scheduler within " << timeout << " s\n";
    return 3;
  }
  std::cout << (answer == 0 ? "accepted" : "refused") << (detail.empty() ? "" : ": " + detail) << "\n";
  return answer;
}
