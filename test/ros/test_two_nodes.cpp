// rostest: two droplet_sph nodes under one master, in namespaces /a and /b with different
// scenes. Each runs its own scene, and a request to one leaves the other as it was.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <map>
#include <mutex>

#include "droplet_sph/ContactAngle.h"
#include "droplet_sph/SetContactAngle.h"
#include "droplet_sph/SolverStatus.h"

using namespace droplet_sph;

namespace {

std::mutex m;
std::map<std::string, SolverStatus> status;
std::map<std::string, ContactAngle> angle;

template <class Pred>
bool waitFor(Pred pred, double seconds) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::WallTime::now() < end) {
    {
      std::lock_guard<std::mutex> lock(m);
      if (pred()) return true;
    }
    ros::WallDuration(0.05).sleep();
  }
  std::lock_guard<std::mutex> lock(m);
  return pred();
}

TEST(TwoNodes, EachRunsItsOwnScene) {
  ASSERT_TRUE(waitFor([] { return status.count("a") && status.count("b"); }, 60.0)) << "no status from both";
  ASSERT_TRUE(waitFor([] { return status["a"].step > 10 && status["b"].step > 10; }, 60.0));
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(status["a"].state, "running");
  EXPECT_EQ(status["b"].state, "running");
  // default.yaml (relax60 half drop at 0.5/45) and cap_hysteresis.yaml are different scenes.
  EXPECT_NE(status["a"].fluid_particles, status["b"].fluid_particles);
  // Each in its own frame (the namespace's), so that rviz draws them side by side.
  EXPECT_EQ(status["a"].header.frame_id, "a/droplet_sph");
  EXPECT_EQ(status["b"].header.frame_id, "b/droplet_sph");
}

// ~origin (two_nodes.launch: b 1.5 m beside a): the static transforms from world differ.
TEST(TwoNodes, TheirFramesSitSideBySideInWorld) {
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  const auto a = buffer.lookupTransform("world", "a/droplet_sph", ros::Time(0), ros::Duration(10.0));
  const auto b = buffer.lookupTransform("world", "b/droplet_sph", ros::Time(0), ros::Duration(10.0));
  EXPECT_EQ(a.transform.translation.x, 0.0);
  EXPECT_EQ(b.transform.translation.x, 1.5);
  EXPECT_EQ(b.transform.rotation.w, 1.0);
}

TEST(TwoNodes, ARequestToOneLeavesTheOther) {
  ASSERT_TRUE(waitFor([] { return angle.count("a") && angle.count("b"); }, 30.0));
  double before;
  {
    std::lock_guard<std::mutex> lock(m);
    before = angle["b"].theta_d_deg;
  }
  SetContactAngle srv;
  srv.request.mode = "static", srv.request.theta_deg = 110.0;
  ASSERT_TRUE(ros::service::call("/a/droplet_sph/set_contact_angle", srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_TRUE(waitFor([] { return std::abs(angle["a"].theta_d_deg - 110.0) < 1e-9; }, 10.0));
  ros::WallDuration(0.5).sleep();
  std::lock_guard<std::mutex> lock(m);
  // b (hysteresis between 40 and 70): its theta_D moves inside its own window, never to 110.
  EXPECT_LE(angle["b"].theta_d_deg, 70.0 + 1e-6) << "before: " << before;
  EXPECT_GE(angle["b"].theta_d_deg, 40.0 - 1e-6);
  EXPECT_NEAR(angle["b"].theta_a_deg, 70.0, 1e-9);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "droplet_sph_two_nodes_test");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);
  spinner.start();
  std::vector<ros::Subscriber> subs;
  for (const std::string ns : {"a", "b"}) {
    subs.push_back(nh.subscribe<SolverStatus>("/" + ns + "/droplet_sph/status", 10,
                                              [ns](const SolverStatus::ConstPtr& s) {
                                                std::lock_guard<std::mutex> lock(m);
                                                status[ns] = *s;
                                              }));
    subs.push_back(nh.subscribe<ContactAngle>("/" + ns + "/droplet_sph/contact_angle", 10,
                                              [ns](const ContactAngle::ConstPtr& a) {
                                                std::lock_guard<std::mutex> lock(m);
                                                angle[ns] = *a;
                                              }));
  }
  ros::service::waitForService("/a/droplet_sph/set_contact_angle", 60000);
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
