/// execution: the execution nodelet in a process of its own (for integrators without a nodelet manager).
#include <rossini_ros/nodelet_main.h>

int main(int argc, char** argv) {
  return rossini_ros::runNodelet(argc, argv, "execution", "rossini_execution/ExecutionNodelet");
}
