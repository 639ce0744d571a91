/// cbf_controller: the CBF nodelet (rossini_mobile/CbfNodelet) in a process of its own.
#include <rossini_ros/nodelet_main.h>

int main(int argc, char** argv) {
  return rossini_ros::runNodelet(argc, argv, "cbf_controller", "rossini_mobile/CbfNodelet");
}
