#include <ros/ros.h>
#include <ros/xmlrpc_manager.h>

#include <csignal>
#include <cstdio>

#include "droplet_sph/ros/DropletSphNode.hpp"

namespace {
// SIGINT (Ctrl-C, a launch shutdown) and SIGTERM (kill, a launch's escalation) end the run as
// a stop: the handler only raises this flag; main then destroys the node while ROS is still
// up (its destructor records the last state, writes summary.json and logs the stop) and
// shuts ROS down, which unregisters the node from the master.
// `rosnode kill` (the master API's shutdown call) takes the same way: without this, roscpp
// shuts ROS down first and the stop could not be logged.
volatile std::sig_atomic_t g_stop = 0;
extern "C" void onSignal(int) { g_stop = 1; }
void onShutdownRequest(XmlRpc::XmlRpcValue&, XmlRpc::XmlRpcValue& result) {
  g_stop = 1;
  result = ros::xmlrpc::responseInt(1, "", 0);
}
}  // namespace

int main(int argc, char** argv) {
  // Log lines reach a file or pipe as they are written, not when a buffer fills.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(argc, argv, "droplet_sph_node", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  ros::NodeHandle nh, pnh("~");
  ros::XMLRPCManager::instance()->unbind("shutdown");
  ros::XMLRPCManager::instance()->bind("shutdown", onShutdownRequest);
  try {
    droplet_sph::DropletSphNode node(nh, pnh);
    ros::AsyncSpinner spinner(2);
    spinner.start();
    while (ros::ok() && !g_stop) ros::WallDuration(0.05).sleep();
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), e.what());
    return 2;
  }
  ros::shutdown();
  return 0;
}
