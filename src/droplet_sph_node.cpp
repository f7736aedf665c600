#include <ros/ros.h>

#include "droplet_sph/ros/DropletSphNode.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "droplet_sph_node");
  ros::NodeHandle nh, pnh("~");
  try {
    droplet_sph::DropletSphNode node(nh, pnh);
    ros::AsyncSpinner spinner(2);
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("droplet_sph_node: %s", e.what());
    return 2;
  }
  return 0;
}
