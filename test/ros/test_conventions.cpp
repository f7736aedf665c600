// rostest of droplet_sph_node as a simulator (docs/ros_api.md): /clock and sim-time stamps
// under use_sim_time, the std_srvs services and every transition of the run-state table,
// ~write_checkpoint, /diagnostics levels, and the quiet publishing of a finished run.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_srvs/Empty.h>
#include <std_srvs/Trigger.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>

#include "droplet_sph/ContactAngle.h"
#include "droplet_sph/Control.h"
#include "droplet_sph/DropletSphConfig.h"
#include "droplet_sph/LoadCheckpoint.h"
#include "droplet_sph/LoadScene.h"
#include "droplet_sph/SaveSnapshot.h"
#include "droplet_sph/SetContactAngle.h"
#include "droplet_sph/SolverStatus.h"
#include "wait_for.hpp"

using namespace droplet_sph;

namespace {

std::mutex m;
SolverStatus lastStatus;
ContactAngle lastAngle;
diagnostic_msgs::DiagnosticStatus lastDiagnostic;
std::vector<double> clocks;  // every /clock received, seconds
int statusCount = 0, diagnosticCount = 0;

template <class T>
T locked(const T& v) {
  std::lock_guard<std::mutex> lock(m);
  return v;
}

SolverStatus status() { return locked(lastStatus); }
bool inState(const std::string& s, double seconds = 10.0) {
  return waitFor([&] { return status().state == s; }, seconds);
}

// std_srvs/Empty: true when the node applied it (a refusal is the call's failure).
bool empty(const std::string& name) {
  std_srvs::Empty srv;
  return ros::service::call("/droplet_sph/" + name, srv);
}

std_srvs::Trigger::Response trigger(const std::string& name) {
  std_srvs::Trigger srv;
  EXPECT_TRUE(ros::service::call("/droplet_sph/" + name, srv)) << name;
  return srv.response;
}

Control::Response control(const std::string& command, uint32_t steps = 0) {
  Control srv;
  srv.request.command = command, srv.request.steps = steps;
  EXPECT_TRUE(ros::service::call("/droplet_sph/control", srv)) << command;
  return srv.response;
}

SetContactAngle::Response setAngle(double theta) {
  SetContactAngle srv;
  srv.request.theta_deg = theta;
  EXPECT_TRUE(ros::service::call("/droplet_sph/set_contact_angle", srv));
  return srv.response;
}

// The default scene cut to end at t = end (a run that finishes within seconds).
std::string shortScene(double end) {
  std::ifstream in(std::string(DROPLET_SPH_SOURCE_DIR) + "/config/scenes/default.yaml");
  std::stringstream text;
  text << in.rdbuf();
  return std::regex_replace(text.str(), std::regex("\ntime: [^\n]*"), "\ntime: {dt: 7e-5, end: " + std::to_string(end) + "}");
}

LoadScene::Response loadYaml(const std::string& yaml) {
  LoadScene srv;
  srv.request.yaml = yaml;
  EXPECT_TRUE(ros::service::call("/droplet_sph/load_scene", srv));
  return srv.response;
}

// Under use_sim_time: /clock carries the run's time (never 0), it advances with the steps,
// and the headers carry the same sim time, not the wall clock.
TEST(Conventions, ClockAndStampsAreTheSimulationsTime) {
  ASSERT_TRUE(waitFor([] { return locked(clocks).size() >= 10; }, 20.0)) << "no /clock";
  const std::vector<double> c = locked(clocks);
  for (double t : c) EXPECT_GT(t, 0.0);
  EXPECT_GT(c.back(), c.front());  // running: the clock advances
  EXPECT_LT(c.back(), 100.0);      // sim time of a drop scene, not seconds since 1970
  ASSERT_TRUE(inState("running"));
  const SolverStatus s = status();
  // ros::Time keeps nanoseconds: the stamp is the sim time rounded to 1 ns.
  EXPECT_NEAR(s.header.stamp.toSec(), s.sim_time, 1e-9);
  EXPECT_TRUE(ros::Time::isSimTime());
  EXPECT_NEAR(ros::Time::now().toSec(), locked(clocks).back(), 0.5);  // this node's time is the node's clock
}

// The std_srvs services and the run-state table (docs/ros_api.md), every row.
TEST(Conventions, StdSrvsFollowTheStateTable) {
  ASSERT_TRUE(empty("pause"));
  ASSERT_TRUE(inState("paused"));
  const uint64_t held = status().step;
  ros::WallDuration(0.5).sleep();
  EXPECT_EQ(status().step, held);
  const auto one = trigger("step");
  EXPECT_TRUE(one.success) << one.message;
  ASSERT_TRUE(waitFor([&] { return status().step == held + 1; }, 10.0));
  EXPECT_EQ(status().state, "paused");
  ASSERT_TRUE(empty("unpause_physics"));  // gazebo's name
  ASSERT_TRUE(inState("running"));
  ASSERT_TRUE(empty("pause_physics"));
  ASSERT_TRUE(inState("paused"));
  ASSERT_TRUE(empty("reset_simulation"));  // a paused run stays paused at t = 0
  ASSERT_TRUE(waitFor([] { return status().step == 0; }, 10.0));
  EXPECT_EQ(status().state, "paused");

  // A run that finishes: every run-control request but reset is refused, naming the state.
  const auto loaded = loadYaml(shortScene(0.01));
  ASSERT_TRUE(loaded.success) << loaded.message;
  ASSERT_TRUE(empty("unpause"));
  ASSERT_TRUE(inState("finished", 60.0));
  EXPECT_FALSE(empty("pause"));
  EXPECT_FALSE(empty("unpause"));
  const auto step = trigger("step");
  EXPECT_FALSE(step.success);
  EXPECT_NE(step.message.find("state is finished"), std::string::npos) << step.message;
  const auto resume = control("resume");
  EXPECT_FALSE(resume.success);
  EXPECT_NE(resume.message.find("state is finished"), std::string::npos) << resume.message;
  EXPECT_FALSE(control("pause").success);
  EXPECT_FALSE(control("step", 3).success);
  // An angle set on a finished run is the scene's from then on: kept across reset.
  const auto angle = setAngle(75.0);
  EXPECT_TRUE(angle.success) << angle.message;
  // A finished run publishes on change and once a second, not at the asked 20 Hz.
  const int n0 = locked(statusCount);
  ros::WallDuration(3.0).sleep();
  const int quiet = locked(statusCount) - n0;
  EXPECT_GE(quiet, 2);  // once a second (and once for the new theta_D)
  EXPECT_LE(quiet, 6);  // 20 Hz would be 60
  // reset honours autostart (true here): a finished run restarts running, at the angle set
  // (and, 143 steps on, finishes again).
  ASSERT_TRUE(empty("reset"));
  ASSERT_TRUE(waitFor([] { return status().step == 0 || status().state == "running"; }, 10.0));
  ASSERT_TRUE(waitFor([] { return std::abs(locked(lastAngle).theta_d_deg - 75.0) < 1e-9; }, 5.0))
      << locked(lastAngle).theta_d_deg;
  ASSERT_TRUE(inState("finished", 60.0));
  dynamic_reconfigure::Client<DropletSphConfig> client("/droplet_sph");
  DropletSphConfig cfg;
  ASSERT_TRUE(client.getCurrentConfiguration(cfg, ros::Duration(10.0)));
  EXPECT_NEAR(cfg.theta_deg, 75.0, 1e-9);  // the reconfigure fields follow: the angle kept,
  EXPECT_TRUE(cfg.paused);                 // and not running
  // A longer run: its scene's angle (60) and paused false while it runs.
  ASSERT_TRUE(loadYaml(shortScene(1.0)).success);
  ASSERT_TRUE(inState("running"));
  ASSERT_TRUE(waitFor([&] {
    DropletSphConfig now;
    return client.getCurrentConfiguration(now, ros::Duration(1.0)) && !now.paused && std::abs(now.theta_deg - 60.0) < 1e-9;
  }, 5.0));
  ASSERT_TRUE(client.getCurrentConfiguration(cfg, ros::Duration(1.0)));
  // Out of range through reconfigure is refused as through the service (never clamped and
  // applied): 200 arrives clamped to the field's end, 180, which the shared check refuses.
  cfg.theta_deg = 200.0;
  ASSERT_TRUE(client.setConfiguration(cfg));
  EXPECT_NEAR(cfg.theta_deg, 60.0, 1e-9);
  ros::WallDuration(0.3).sleep();
  EXPECT_NEAR(locked(lastAngle).theta_d_deg, 60.0, 1e-6);
  ASSERT_TRUE(empty("pause"));
  ASSERT_TRUE(waitFor([&] {
    DropletSphConfig now;
    return client.getCurrentConfiguration(now, ros::Duration(1.0)) && now.paused;
  }, 5.0));
  // ~scene follows load_scene.
  std::string scene;
  ASSERT_TRUE(ros::param::get("/droplet_sph/scene", scene));
  EXPECT_EQ(scene, "");  // loaded from YAML
  std::string yaml;
  ASSERT_TRUE(ros::param::get("/droplet_sph/scene_yaml", yaml));
  EXPECT_NE(yaml.find("end: 1.0"), std::string::npos);
}

// ~write_checkpoint writes now and names the file; load_checkpoint continues it; a snapshot
// given as a checkpoint is named for what it is.
TEST(Conventions, CheckpointOnDemandAndSnapshotsNamed) {
  ASSERT_TRUE(loadYaml(shortScene(1.0)).success);
  ASSERT_TRUE(waitFor([] { return status().step < 5 && (status().state == "running" || status().state == "paused"); }, 10.0));
  ASSERT_TRUE(empty("pause"));
  ASSERT_TRUE(inState("paused"));
  ros::WallDuration(0.2).sleep();
  const uint64_t at = status().step + 20;
  ASSERT_TRUE(control("step", 20).success);
  ASSERT_TRUE(waitFor([&] { return status().step == at; }, 20.0));
  const auto written = trigger("write_checkpoint");
  ASSERT_TRUE(written.success) << written.message;
  const std::string path = written.message.substr(6, written.message.find(" (t =") - 6);  // "wrote PATH (t = ..."
  EXPECT_TRUE(std::filesystem::path(path).is_absolute()) << path;
  EXPECT_TRUE(std::filesystem::exists(path)) << path;
  EXPECT_NE(written.message.find("step " + std::to_string(at) + ")"), std::string::npos) << written.message;
  ASSERT_TRUE(control("step", 5).success);
  ASSERT_TRUE(waitFor([&] { return status().step == at + 5; }, 20.0));
  LoadCheckpoint load;
  load.request.path = path;
  ASSERT_TRUE(ros::service::call("/droplet_sph/load_checkpoint", load));
  EXPECT_TRUE(load.response.success) << load.response.message;
  EXPECT_TRUE(waitFor([&] { return status().step == at; }, 10.0)) << status().step;
  SaveSnapshot save;
  save.request.path = std::filesystem::path(path).parent_path() / "snapshot.h5";
  save.request.overwrite = true;  // an earlier run of this test left one
  ASSERT_TRUE(ros::service::call("/droplet_sph/save_snapshot", save));
  ASSERT_TRUE(save.response.success) << save.response.message;
  load.request.path = save.request.path;
  ASSERT_TRUE(ros::service::call("/droplet_sph/load_checkpoint", load));
  EXPECT_FALSE(load.response.success);
  EXPECT_NE(load.response.message.find("is a snapshot or run record (frames), not a checkpoint"), std::string::npos)
      << load.response.message;
  EXPECT_EQ(status().step, at);  // the refused load changed nothing
}

// Paths from the graph stay inside ~data_root (here ~output_dir): .., absolute paths and a
// symlink leading out are refused, an existing file is replaced only with overwrite.
TEST(Conventions, ServicePathsStayInsideTheDataRoot) {
  namespace fs = std::filesystem;
  std::string root;
  ASSERT_TRUE(ros::param::get("~output_dir", root));
  root = fs::canonical(root).string();
  std::string shown;
  ASSERT_TRUE(ros::param::get("/droplet_sph/data_root", shown));
  EXPECT_EQ(shown, root);
  const fs::path outside = fs::path(root).parent_path() / "outside_data_root";
  fs::create_directories(outside);
  std::error_code ec;
  fs::remove(fs::path(root) / "link", ec);
  fs::create_directory_symlink(outside, fs::path(root) / "link");
  auto save = [](const std::string& path, bool overwrite) {
    SaveSnapshot srv;
    srv.request.path = path, srv.request.overwrite = overwrite;
    EXPECT_TRUE(ros::service::call("/droplet_sph/save_snapshot", srv));
    return srv.response;
  };
  for (const std::string& escape : {std::string("../outside_data_root/a.h5"), (outside / "b.h5").string(),
                                    std::string("link/c.h5"), std::string("sub/../../outside_data_root/d.h5")}) {
    const auto r = save(escape, true);
    EXPECT_FALSE(r.success) << escape;
    EXPECT_NE(r.message.find("outside ~data_root = " + root), std::string::npos) << r.message;
  }
  EXPECT_TRUE(fs::is_empty(outside));  // nothing was written out there
  fs::remove(fs::path(root) / "inside.h5", ec), fs::remove(fs::path(root) / "inside.xdmf", ec);
  const auto first = save("inside.h5", false);
  ASSERT_TRUE(first.success) << first.message;
  EXPECT_EQ(first.message.rfind("wrote " + root + "/inside.h5 and " + root + "/inside.xdmf (t = ", 0), 0u) << first.message;
  const auto again = save("inside.h5", false);
  EXPECT_FALSE(again.success);
  EXPECT_NE(again.message.find("exists (set overwrite: true to replace it)"), std::string::npos) << again.message;
  EXPECT_TRUE(save("inside.h5", true).success);
  LoadScene scene;
  scene.request.path = "../../../../../../../../etc/hostname";
  ASSERT_TRUE(ros::service::call("/droplet_sph/load_scene", scene));
  EXPECT_FALSE(scene.response.success);
  EXPECT_NE(scene.response.message.find("outside ~data_root"), std::string::npos) << scene.response.message;
  LoadCheckpoint checkpoint;
  checkpoint.request.path = "link/none.h5";
  ASSERT_TRUE(ros::service::call("/droplet_sph/load_checkpoint", checkpoint));
  EXPECT_FALSE(checkpoint.response.success);
  EXPECT_NE(checkpoint.response.message.find("outside ~data_root"), std::string::npos) << checkpoint.response.message;
}

// /diagnostics: OK while a healthy run goes, ERROR with the reason once it has blown up.
TEST(Conventions, DiagnosticsLevels) {
  ASSERT_TRUE(loadYaml(shortScene(1.0)).success);
  ASSERT_TRUE(empty("unpause"));
  ASSERT_TRUE(inState("running"));
  const int n0 = locked(diagnosticCount);
  ASSERT_TRUE(waitFor([&] { return locked(diagnosticCount) >= n0 + 2; }, 5.0));
  diagnostic_msgs::DiagnosticStatus d = locked(lastDiagnostic);
  EXPECT_EQ(d.level, diagnostic_msgs::DiagnosticStatus::OK) << d.message;
  EXPECT_EQ(d.name, "/droplet_sph: solver");
  std::map<std::string, std::string> values;
  for (const auto& kv : d.values) values[kv.key] = kv.value;
  for (const char* key : {"state", "sim_time", "publish_rate_hz", "publish_rate_asked_hz", "real_time_factor",
                          "steps_per_s", "mass_drift_rel", "density_deviation", "last_error"})
    EXPECT_EQ(values.count(key), 1u) << key;
  EXPECT_EQ(values["state"], "running");
  EXPECT_NEAR(std::stod(values["publish_rate_hz"]), 20.0, 5.0);  // achieved, over the last second
  std::ifstream in(std::string(DROPLET_SPH_SOURCE_DIR) + "/test/cli/blowup.yaml");
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_TRUE(loadYaml(text.str()).success);
  ASSERT_TRUE(inState("failed", 60.0));
  ASSERT_TRUE(waitFor([] { return locked(lastDiagnostic).level == diagnostic_msgs::DiagnosticStatus::ERROR; }, 5.0));
  d = locked(lastDiagnostic);
  EXPECT_NE(d.message.find("blow-up"), std::string::npos) << d.message;
  EXPECT_FALSE(trigger("write_checkpoint").success);  // a failed state is not checkpointed
  ASSERT_TRUE(empty("reset"));  // the start state (autostart): running, OK again
  ASSERT_TRUE(inState("running"));
  ASSERT_TRUE(empty("pause"));
}

void onStatus(const SolverStatus::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(m);
  lastStatus = *msg, ++statusCount;
}
void onAngle(const ContactAngle::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(m);
  lastAngle = *msg;
}
void onClock(const rosgraph_msgs::Clock::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(m);
  clocks.push_back(msg->clock.toSec());
}
void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(m);
  for (const auto& st : msg->status)
    if (st.hardware_id == "/droplet_sph") lastDiagnostic = st, ++diagnosticCount;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "droplet_sph_conventions_test");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);
  spinner.start();
  auto s1 = nh.subscribe("/droplet_sph/status", 10, onStatus);
  auto s2 = nh.subscribe("/droplet_sph/contact_angle", 10, onAngle);
  auto s3 = nh.subscribe("/clock", 100, onClock);
  auto s4 = nh.subscribe("/diagnostics", 10, onDiagnostics);
  ros::service::waitForService("/droplet_sph/control", 30000);
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
