// rostest of droplet_sph_node: topics and their rates, services, bad requests, rapid
// calls, live tuning through dynamic_reconfigure (its real server and client), and the
// recorded bag (read back with the rosbag API).
#include <dynamic_reconfigure/client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>

#include "droplet_sph/ContactAngle.h"
#include "droplet_sph/Control.h"
#include "droplet_sph/DropletSphConfig.h"
#include "droplet_sph/LoadScene.h"
#include "droplet_sph/SetContactAngle.h"
#include "droplet_sph/SolverStatus.h"
#include "wait_for.hpp"
#include "droplet_sph/SpreadFactor.h"
#include "droplet_sph/core/DynamicAngle.hpp"

using namespace droplet_sph;

namespace {

struct Latest {
  std::mutex m;
  SolverStatus status;
  ContactAngle angle;
  SpreadFactor spread;
  sensor_msgs::PointCloud2 cloud;
  visualization_msgs::MarkerArray markers;
  int statusCount = 0, cloudCount = 0, markerCount = 0;
};
Latest latest;

template <class T>
T get(T Latest::*field) {
  std::lock_guard<std::mutex> lock(latest.m);
  return latest.*field;
}

// A one-off service call (a new connection, as `rosservice call` makes it) that reached the
// node and got its answer. roscpp's one-off calls fail in transport now and then: call()
// returns false although the server answered (ros_comm issue #1976; 22 in 15,000 calls on
// this 2-core VM with the solver running, none in 15,000 over a persistent connection). Such
// a failure is retried, at most twice, and counted; a node that stops answering still fails.
// `step` is not retried: a lost answer may hide an applied request, and its test counts steps.
int transportFailures = 0;

template <class Srv>
bool call(const std::string& name, Srv& srv, int tries = 3) {
  for (int attempt = 0; attempt < tries; ++attempt) {
    if (ros::service::call(name, srv)) return true;
    ++transportFailures;
    std::cout << "transport failure calling " << name << " (try " << attempt + 1 << " of " << tries << ")\n";
    if (attempt + 1 < tries) ros::WallDuration(0.05).sleep();
  }
  return false;
}

bool control(const std::string& cmd, uint32_t steps = 0, std::string* msg = nullptr) {
  Control srv;
  srv.request.command = cmd;
  srv.request.steps = steps;
  EXPECT_TRUE(call("/droplet_sph/control", srv, cmd == "step" ? 1 : 3)) << cmd;
  if (msg) *msg = srv.response.message;
  return srv.response.success;
}

bool setAngle(double theta, const std::string& mode = "static", double thetaE = 0.0, std::string* msg = nullptr) {
  SetContactAngle srv;
  srv.request.theta_deg = theta;
  srv.request.mode = mode;
  srv.request.theta_e_deg = thetaE;
  EXPECT_TRUE(call("/droplet_sph/set_contact_angle", srv));
  if (msg) *msg = srv.response.message;
  return srv.response.success;
}

// Status seen after the node had time to publish a fresh one.
SolverStatus freshStatus() {
  const int n = get(&Latest::statusCount);
  waitFor([&] { return get(&Latest::statusCount) >= n + 2; }, 5.0);  // paused: once a second
  return get(&Latest::status);
}

TEST(Node, PublishesWellFormedTopicsAtTheConfiguredRate) {
  ASSERT_TRUE(waitFor([] { return get(&Latest::cloudCount) > 0; }, 20.0)) << "no ~particles";
  const int c0 = get(&Latest::cloudCount);
  ros::WallDuration(3.0).sleep();
  const double rate = (get(&Latest::cloudCount) - c0) / 3.0;
  double expected = 20;
  ros::param::get("~rate", expected);
  std::cout << "measured ~particles rate " << rate << " Hz (configured " << expected << ")\n";
  EXPECT_NEAR(rate, expected, 0.25 * expected);  // wall-clock timer; 25% for a loaded CI machine
  const sensor_msgs::PointCloud2 c = get(&Latest::cloud);
  const SolverStatus s = get(&Latest::status);
  ASSERT_EQ(c.fields.size(), 9u);
  EXPECT_EQ(c.fields[0].name, "x");
  EXPECT_EQ(c.fields[7].name, "phase");
  EXPECT_EQ(c.fields[8].name, "mirror");
  EXPECT_EQ(c.point_step, 36u);
  // One point per particle (fluid + wall) and one per particle's image across the default
  // scene's symmetry plane x = 0 (~mirror_symmetry is on by default).
  EXPECT_EQ(c.width * c.height, 2 * s.particles);
  EXPECT_GT(s.fluid_particles, 1000u);
  EXPECT_EQ(c.header.frame_id, "droplet_sph");
}

// What rviz needs: markers explaining the angle (circle, tangents, text, base) and a
// transform from the fixed frame `world` to the node's frame.
TEST(Node, MarkersAndTransformForRviz) {
  ASSERT_TRUE(waitFor([] {
    const auto a = get(&Latest::markers);
    return std::any_of(a.markers.begin(), a.markers.end(), [](const auto& m) { return m.ns == "base"; });
  }, 30.0)) << "no base marker (the drop touches the wall from the start)";
  const visualization_msgs::MarkerArray a = get(&Latest::markers);
  std::map<std::string, int> count;
  for (const auto& m : a.markers) ++count[m.ns];
  EXPECT_EQ(a.markers.front().action, visualization_msgs::Marker::DELETEALL);
  EXPECT_EQ(count["fitted_circle"], 2);  // the arc and its label
  EXPECT_EQ(count["wall_tangent"], 2);   // the half drop's line and its mirror image
  EXPECT_EQ(count["angles"], 2);
  EXPECT_EQ(a.markers.back().header.frame_id, "droplet_sph");
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  EXPECT_TRUE(buffer.canTransform("world", "droplet_sph", ros::Time(0), ros::Duration(5.0)));
}

TEST(Node, PauseStepAndReset) {
  ASSERT_TRUE(control("pause"));
  SolverStatus a = freshStatus();
  ros::WallDuration(0.5).sleep();
  SolverStatus b = freshStatus();
  EXPECT_EQ(a.step, b.step);  // paused: no sim time passes
  EXPECT_EQ(b.state, "paused");
  ASSERT_TRUE(control("step", 7));
  ASSERT_TRUE(waitFor([&] { return get(&Latest::status).step == b.step + 7; }, 10.0));
  ros::WallDuration(0.5).sleep();
  EXPECT_EQ(freshStatus().step, b.step + 7);  // exactly 7, then paused
  ASSERT_TRUE(control("reset"));
  ASSERT_TRUE(waitFor([] { return get(&Latest::status).step == 0; }, 10.0));
  EXPECT_EQ(freshStatus().sim_time, 0.0);
  ASSERT_TRUE(control("resume"));
  ASSERT_TRUE(waitFor([] { return get(&Latest::status).step > 10; }, 10.0));
}

TEST(Node, SetContactAngleIsAppliedAndMovesTheDrop) {
  ASSERT_TRUE(control("reset"));
  ASSERT_TRUE(setAngle(120.0));
  ASSERT_TRUE(waitFor([] { return std::abs(get(&Latest::angle).theta_d_deg - 120.0) < 1e-9; }, 5.0));
  ASSERT_TRUE(waitFor([] { return get(&Latest::status).sim_time > 0.02; }, 30.0));
  const double start = get(&Latest::angle).fit_deg;
  // From 90 degrees toward 120: the fitted angle must rise (measured ~5 degrees by t = 0.2).
  EXPECT_TRUE(waitFor([&] { return get(&Latest::angle).fit_deg > start + 1.0; }, 60.0))
      << "fit angle stayed at " << get(&Latest::angle).fit_deg << " from " << start;
}

TEST(Node, DynamicModeAppliesKistlersLaw) {
  ASSERT_TRUE(control("resume"));
  ASSERT_TRUE(setAngle(0.0, "dynamic", 75.0));  // theta_deg is unused in dynamic mode
  // Kistler's law gives theta_e while the line rests or recedes and more while it
  // advances: theta_D = f_H(Ca + f_H^-1(theta_e)), Ca = mu U / alpha (default scene: mu 0.15,
  // alpha 1). How fast the line moves depends on how long the last test held 120 degrees
  // (wall-clock timing), so theta_D is checked against the law at the published line speed:
  // at or above theta_e, and at most the law's value at the largest speed seen around it
  // (plus 20%: the angle and speed topics come from neighbouring snapshots).
  ASSERT_TRUE(waitFor([] { return get(&Latest::angle).theta_d_deg < 119.0; }, 5.0))  // the last test set 120
      << get(&Latest::angle).theta_d_deg;
  const double thetaE = 75.0 * M_PI / 180.0;
  for (int k = 0; k < 10; ++k) {
    const double u0 = get(&Latest::spread).contact_line_speed;
    const double theta = get(&Latest::angle).theta_d_deg;
    const double u1 = get(&Latest::spread).contact_line_speed;
    const double uMax = 1.2 * std::max({0.0, std::isfinite(u0) ? u0 : 0.0, std::isfinite(u1) ? u1 : 0.0});
    EXPECT_GE(theta, 75.0 - 1e-9);
    EXPECT_LE(theta, droplet_sph::kistlerAngle(0.15 * uMax / 1.0, thetaE) * 180.0 / M_PI + 0.5)
        << "line speed " << u0 << " .. " << u1;
    ros::WallDuration(0.1).sleep();
  }
  EXPECT_TRUE(std::isfinite(get(&Latest::spread).contact_line_speed));
  EXPECT_FALSE(setAngle(60.0, "dynamic", 180.0));  // theta_e out of range
  ASSERT_TRUE(setAngle(90.0));                       // back to a fixed angle
  EXPECT_TRUE(waitFor([] { return std::abs(get(&Latest::angle).theta_d_deg - 90.0) < 1e-9; }, 5.0));
}

TEST(Node, BadRequestsAreRefusedAndTheNodeKeepsRunning) {
  std::string msg;
  EXPECT_FALSE(setAngle(200.0));
  EXPECT_FALSE(setAngle(std::nan("")));
  EXPECT_FALSE(setAngle(0.0));
  EXPECT_FALSE(setAngle(60.0, "sideways"));
  EXPECT_FALSE(control("fly", 0, &msg));
  EXPECT_NE(msg.find("allowed"), std::string::npos) << msg;
  EXPECT_FALSE(control("step", 0));
  EXPECT_TRUE(control("resume"));
  const uint64_t before = get(&Latest::status).step;
  EXPECT_TRUE(waitFor([&] { return get(&Latest::status).step > before; }, 10.0));
  EXPECT_EQ(get(&Latest::status).last_error, "");
  // Accepted, with a note: 20 degrees is outside the range the model reaches.
  EXPECT_TRUE(setAngle(20.0, "static", 0.0, &msg));
  EXPECT_NE(msg.find("note: theta_D = 20 degrees is outside"), std::string::npos) << msg;
  EXPECT_TRUE(setAngle(90.0, "static", 0.0, &msg));
  EXPECT_EQ(msg.find("note"), std::string::npos) << msg;
}

// Live tuning with dynamic_reconfigure: the same checks as the services, a refused change
// returns to the value in force while the run goes on, and a service call shows in the config.
TEST(Node, ReconfigureTunesTheRunThroughTheSameChecks) {
  std::mutex m;
  DropletSphConfig shown;
  int updates = 0;
  dynamic_reconfigure::Client<DropletSphConfig> client("/droplet_sph", [&](const DropletSphConfig& c) {
    std::lock_guard<std::mutex> lock(m);
    shown = c, ++updates;
  });
  DropletSphConfig c;
  ASSERT_TRUE(client.getCurrentConfiguration(c, ros::Duration(10.0)));
  EXPECT_EQ(c.angle_law, "static");
  EXPECT_NEAR(c.theta_deg, 90.0, 1e-9);  // the last test's service call shows here
  ASSERT_TRUE(control("resume"));

  c.theta_deg = 75.0;
  ASSERT_TRUE(client.setConfiguration(c));
  EXPECT_NEAR(c.theta_deg, 75.0, 1e-9);  // accepted: the server's reply keeps it
  EXPECT_TRUE(waitFor([] { return std::abs(get(&Latest::angle).theta_d_deg - 75.0) < 1e-9; }, 5.0));

  // A reversed hysteresis pair (theta_r above theta_a) goes through the service's checks:
  // refused, the static angle kept.
  c.angle_law = "hysteresis", c.theta_a_deg = 50.0, c.theta_r_deg = 80.0;
  ASSERT_TRUE(client.setConfiguration(c));
  EXPECT_EQ(c.angle_law, "static");
  EXPECT_NEAR(c.theta_deg, 75.0, 1e-9);
  const uint64_t before = get(&Latest::status).step;
  EXPECT_TRUE(waitFor([&] { return get(&Latest::status).step > before + 5; }, 10.0));  // still running
  EXPECT_NEAR(get(&Latest::angle).theta_d_deg, 75.0, 1e-9);
  EXPECT_EQ(get(&Latest::status).state, "running");

  // The publish rate: 5 Hz measured over 3 s, then back to the rostest's 20.
  c.publish_rate = 5.0;
  ASSERT_TRUE(client.setConfiguration(c));
  ros::WallDuration(0.5).sleep();
  const int n0 = get(&Latest::statusCount);
  ros::WallDuration(3.0).sleep();
  const double rate = (get(&Latest::statusCount) - n0) / 3.0;
  EXPECT_NEAR(rate, 5.0, 1.5) << "measured " << rate << " Hz";  // +-1.5: whole messages in 3 s, a loaded CI machine
  c.publish_rate = 20.0;
  ASSERT_TRUE(client.setConfiguration(c));

  // Pause and resume.
  c.paused = true;
  ASSERT_TRUE(client.setConfiguration(c));
  EXPECT_TRUE(waitFor([] { return get(&Latest::status).state == "paused"; }, 5.0));
  const uint64_t held = freshStatus().step;
  ros::WallDuration(0.5).sleep();
  EXPECT_EQ(freshStatus().step, held);
  c.paused = false;
  ASSERT_TRUE(client.setConfiguration(c));
  EXPECT_TRUE(waitFor([&] { return get(&Latest::status).step > held; }, 10.0));

  // A service call shows in the reconfigure fields (what rqt_reconfigure displays).
  ASSERT_TRUE(setAngle(90.0));
  EXPECT_TRUE(waitFor([&] {
    std::lock_guard<std::mutex> lock(m);
    return std::abs(shown.theta_deg - 90.0) < 1e-9;
  }, 5.0));
  ASSERT_TRUE(control("pause"));
  EXPECT_TRUE(waitFor([&] {
    std::lock_guard<std::mutex> lock(m);
    return shown.paused;
  }, 5.0));
  ASSERT_TRUE(control("resume"));
}

// The way a client calls at a high rate: one persistent connection (no master look-up and no
// new TCP connection per call). A dropped connection is re-opened and the request retried.
TEST(Node, FiveHundredRapidCallsLeaveItResponsive) {
  ros::NodeHandle nh;
  ros::ServiceClient client;
  int ok = 0, failedCalls = 0;
  const ros::WallTime t0 = ros::WallTime::now();
  for (int i = 0; i < 500; ++i) {
    SetContactAngle srv;
    srv.request.theta_deg = i % 2 ? 60.0 : 70.0;
    bool answered = false;
    for (int attempt = 0; attempt < 3 && !answered; ++attempt) {
      if (!client.isValid()) client = nh.serviceClient<SetContactAngle>("/droplet_sph/set_contact_angle", true);
      answered = client.call(srv);
      failedCalls += !answered;
    }
    ok += answered && srv.response.success;
  }
  const double perCall = (ros::WallTime::now() - t0).toSec() / 500;
  std::cout << "service round trip " << 1e3 * perCall << " ms, failed calls " << failedCalls << "\n";
  EXPECT_EQ(ok, 500);  // every request reached the node and was accepted
  // None failed in 15,000 such calls here: one that fails on a persistent connection (a drop,
  // or a call that returns false on a valid client) is a defect of ours.
  EXPECT_EQ(failedCalls, 0);
  // And 100 one-off calls, a new connection each (as `rosservice call` makes them). Measured
  // here: 22 transport failures in 15,000 such calls (all answered on the retry), so more
  // than 3 transport failures in 100 calls (expected 0.15) would point at the node, not at roscpp.
  const int failuresBefore = transportFailures;
  int oneOff = 0;
  for (int i = 0; i < 100; ++i) oneOff += setAngle(i % 2 ? 60.0 : 70.0);
  EXPECT_EQ(oneOff, 100);
  EXPECT_LE(transportFailures - failuresBefore, 3);
  const int n = get(&Latest::statusCount);
  EXPECT_TRUE(waitFor([&] { return get(&Latest::statusCount) > n + 3; }, 5.0));
}

TEST(Node, RecordedBagHoldsTheTopics) {
  std::string path;
  ASSERT_TRUE(ros::param::get("~bag", path));
  ASSERT_TRUE(waitFor([&] { return std::ifstream(path).good(); }, 30.0)) << path;
  ros::WallDuration(1.0).sleep();
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  std::map<std::string, int> count;
  std::map<std::string, std::string> type;
  for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
    ++count[m.getTopic()];
    type[m.getTopic()] = m.getDataType();
  }
  EXPECT_EQ(type["/droplet_sph/particles"], "sensor_msgs/PointCloud2");
  EXPECT_EQ(type["/droplet_sph/contact_angle"], "droplet_sph/ContactAngle");
  EXPECT_EQ(type["/droplet_sph/status"], "droplet_sph/SolverStatus");
  EXPECT_EQ(type["/droplet_sph/spread_factor"], "droplet_sph/SpreadFactor");
  // 5 s at 20 Hz, minus the recorder's start-up: at least 40 of each.
  for (const char* t : {"/droplet_sph/particles", "/droplet_sph/status", "/droplet_sph/contact_angle"})
    EXPECT_GE(count[t], 40) << t;
}

TEST(Node, HysteresisModeOnALineForceScene) {
  // The paper's closure (the default scene with closure: eq12, written here): a hysteresis
  // request is refused, naming the closure.
  const std::string eq12Path = std::string(std::getenv("ROS_HOME") ? std::getenv("ROS_HOME") : "/tmp") + "/default_eq12.yaml";
  {
    std::ifstream in(std::string(DROPLET_SPH_SOURCE_DIR) + "/config/scenes/default.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string scene = text.str();
    const std::string model = "  model: corrected\n";
    const size_t at = scene.find(model);
    ASSERT_NE(at, std::string::npos) << "default.yaml has no 'wetting: model: corrected' line";
    scene.insert(at + model.size(), "  closure: eq12\n");
    std::ofstream(eq12Path) << scene;
  }
  LoadScene load;
  load.request.path = eq12Path;
  ASSERT_TRUE(call("/droplet_sph/load_scene", load));
  ASSERT_TRUE(load.response.success) << load.response.message;
  SetContactAngle srv;
  srv.request.mode = "hysteresis";
  srv.request.theta_a_deg = 75.0, srv.request.theta_r_deg = 45.0;
  ASSERT_TRUE(call("/droplet_sph/set_contact_angle", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("closure: line_force"), std::string::npos) << srv.response.message;
  // A line-force scene (the hysteresis cap), then the pair through the service: the node's
  // ~contact_angle reports it, and a reversed pair is refused.
  load.request.path = std::string(DROPLET_SPH_SOURCE_DIR) + "/config/scenes/cap_hysteresis.yaml";
  ASSERT_TRUE(call("/droplet_sph/load_scene", load));
  ASSERT_TRUE(load.response.success) << load.response.message;
  ASSERT_TRUE(control("resume"));
  ASSERT_TRUE(waitFor([] { return std::abs(get(&Latest::angle).theta_a_deg - 70.0) < 1e-9; }, 10.0))
      << get(&Latest::angle).theta_a_deg;  // the scene's own pair first
  ASSERT_TRUE(call("/droplet_sph/set_contact_angle", srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_TRUE(waitFor([] {
    const ContactAngle a = get(&Latest::angle);
    return std::abs(a.theta_a_deg - 75.0) < 1e-9 && std::abs(a.theta_r_deg - 45.0) < 1e-9;
  }, 10.0));
  srv.request.theta_r_deg = 80.0;
  ASSERT_TRUE(call("/droplet_sph/set_contact_angle", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("theta_r_deg = 80"), std::string::npos) << srv.response.message;
  // Every applied angle stays inside the window.
  for (int k = 0; k < 10; ++k) {
    const double theta = get(&Latest::angle).theta_d_deg;
    EXPECT_GE(theta, 45.0 - 1e-6);
    EXPECT_LE(theta, 75.0 + 1e-6);
    ros::WallDuration(0.1).sleep();
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "droplet_sph_node_test");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const boost::function<void(const SolverStatus::ConstPtr&)> onStatus = [](const SolverStatus::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(latest.m);
    latest.status = *m, ++latest.statusCount;
  };
  const boost::function<void(const ContactAngle::ConstPtr&)> onAngle = [](const ContactAngle::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(latest.m);
    latest.angle = *m;
  };
  const boost::function<void(const SpreadFactor::ConstPtr&)> onSpread = [](const SpreadFactor::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(latest.m);
    latest.spread = *m;
  };
  const boost::function<void(const sensor_msgs::PointCloud2::ConstPtr&)> onCloud =
      [](const sensor_msgs::PointCloud2::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(latest.m);
        latest.cloud = *m, ++latest.cloudCount;
      };
  auto s1 = nh.subscribe<SolverStatus>("/droplet_sph/status", 10, onStatus);
  auto s2 = nh.subscribe<ContactAngle>("/droplet_sph/contact_angle", 10, onAngle);
  auto s3 = nh.subscribe<sensor_msgs::PointCloud2>("/droplet_sph/particles", 2, onCloud);
  auto s4 = nh.subscribe<SpreadFactor>("/droplet_sph/spread_factor", 10, onSpread);
  const boost::function<void(const visualization_msgs::MarkerArray::ConstPtr&)> onMarkers =
      [](const visualization_msgs::MarkerArray::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(latest.m);
        latest.markers = *m, ++latest.markerCount;
      };
  auto s5 = nh.subscribe<visualization_msgs::MarkerArray>("/droplet_sph/markers", 2, onMarkers);
  ros::service::waitForService("/droplet_sph/control", 30000);
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
