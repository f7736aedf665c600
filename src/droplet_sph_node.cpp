#include <ros/ros.h>

#include <csignal>

#include "droplet_sph/ros/DropletSphNode.hpp"

namespace {
// SIGINT (Ctrl-C, a launch shutdown) and SIGTERM (kill, a launch's escalation) end the run as
// a stop: ros::requestShutdown only sets a flag, and the node's destructor then records the
// last state, writes summary.json and unregisters from the master.
extern "C" void onSignal(int) { ros::requestShutdown(); }
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "droplet_sph_node", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  ros::NodeHandle nh, pnh("~");
  try {
    droplet_sph::DropletSphNode node(nh, pnh);
    ros::AsyncSpinner spinner(2);
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), e.what());
    return 2;
  }
  return 0;
}
