// RosConversions round trip (no master needed).
#include <gtest/gtest.h>

#include "droplet_sph/ros/RosConversions.hpp"

using namespace droplet_sph;

TEST(RosConversions, PointCloud2RoundTrip) {
  Frame f;
  for (int i = 0; i < 7; ++i) {
    f.x.push_back(0.1 * i), f.y.push_back(-0.2 * i), f.vx.push_back(i), f.vy.push_back(-i);
    f.p.push_back(100 + i), f.rho.push_back(1.0 + 0.01 * i), f.phase.push_back(i % 3), f.id.push_back(i);
  }
  const sensor_msgs::PointCloud2 c = toPointCloud2(f, "droplet_sph", ros::Time(12.5));
  EXPECT_EQ(c.width * c.height, 7u);
  EXPECT_EQ(c.header.frame_id, "droplet_sph");
  ASSERT_EQ(c.fields.size(), 8u);
  const char* names[] = {"x", "y", "z", "vx", "vy", "pressure", "density", "phase"};
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(c.fields[k].name, names[k]);
    EXPECT_EQ(c.fields[k].datatype, sensor_msgs::PointField::FLOAT32);
  }
  const Frame g = fromPointCloud2(c);
  ASSERT_EQ(g.x.size(), 7u);
  for (int i = 0; i < 7; ++i) {  // float32 on the wire: equal to float precision
    EXPECT_FLOAT_EQ(g.x[i], f.x[i]);
    EXPECT_FLOAT_EQ(g.y[i], f.y[i]);
    EXPECT_FLOAT_EQ(g.vx[i], f.vx[i]);
    EXPECT_FLOAT_EQ(g.p[i], f.p[i]);
    EXPECT_FLOAT_EQ(g.rho[i], f.rho[i]);
    EXPECT_EQ(g.phase[i], f.phase[i]);
  }
}
