#include "droplet_sph/ros/RosConversions.hpp"

#include <sensor_msgs/point_cloud2_iterator.h>

namespace droplet_sph {

namespace {
const char* kFields[] = {"x", "y", "z", "vx", "vy", "pressure", "density", "phase"};
constexpr int kNumFields = 8;
}  // namespace

sensor_msgs::PointCloud2 toPointCloud2(const Frame& frame, const std::string& frameId, const ros::Time& stamp) {
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = frameId;
  cloud.header.stamp = stamp;
  cloud.height = 1;
  cloud.width = static_cast<uint32_t>(frame.x.size());
  cloud.is_dense = true;
  cloud.is_bigendian = false;
  cloud.fields.resize(kNumFields);
  for (int k = 0; k < kNumFields; ++k) {
    cloud.fields[k].name = kFields[k];
    cloud.fields[k].offset = 4 * k;
    cloud.fields[k].datatype = sensor_msgs::PointField::FLOAT32;
    cloud.fields[k].count = 1;
  }
  cloud.point_step = 4 * kNumFields;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.data.resize(cloud.row_step);
  float* out = reinterpret_cast<float*>(cloud.data.data());
  for (size_t i = 0; i < frame.x.size(); ++i, out += kNumFields) {
    out[0] = static_cast<float>(frame.x[i]);
    out[1] = static_cast<float>(frame.y[i]);
    out[2] = 0.0f;
    out[3] = static_cast<float>(frame.vx[i]);
    out[4] = static_cast<float>(frame.vy[i]);
    out[5] = static_cast<float>(frame.p[i]);
    out[6] = static_cast<float>(frame.rho[i]);
    out[7] = static_cast<float>(frame.phase[i]);
  }
  return cloud;
}

Frame fromPointCloud2(const sensor_msgs::PointCloud2& cloud) {
  Frame f;
  const size_t n = size_t(cloud.width) * cloud.height;
  sensor_msgs::PointCloud2ConstIterator<float> x(cloud, "x"), y(cloud, "y"), vx(cloud, "vx"), vy(cloud, "vy"),
      p(cloud, "pressure"), rho(cloud, "density"), phase(cloud, "phase");
  for (size_t i = 0; i < n; ++i, ++x, ++y, ++vx, ++vy, ++p, ++rho, ++phase) {
    f.x.push_back(*x), f.y.push_back(*y), f.vx.push_back(*vx), f.vy.push_back(*vy);
    f.p.push_back(*p), f.rho.push_back(*rho), f.phase.push_back(static_cast<int32_t>(*phase));
    f.id.push_back(static_cast<int32_t>(i));
  }
  return f;
}

}  // namespace droplet_sph
