// The one place where core types become ROS messages (and back, for tests).
#pragma once
#include <sensor_msgs/PointCloud2.h>

#include <string>

#include "droplet_sph/core/H5Output.hpp"

namespace droplet_sph {

// PointCloud2 with float32 fields x y z(=0) vx vy pressure density phase, one point per
// particle of the frame, in `frameId`.
sensor_msgs::PointCloud2 toPointCloud2(const Frame& frame, const std::string& frameId, const ros::Time& stamp);
// Back to a frame (float32 precision; id and time are not carried).
Frame fromPointCloud2(const sensor_msgs::PointCloud2& cloud);

}  // namespace droplet_sph
