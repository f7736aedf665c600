#include "droplet_sph/ros/DropletSphNode.hpp"

#include "droplet_sph/core/Analysis.hpp"
#include "droplet_sph/core/Checkpoint.hpp"
#include "droplet_sph/core/Wetting.hpp"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <omp.h>
#include <rosgraph_msgs/Clock.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>
#include <sstream>
#include <type_traits>

#include "droplet_sph/ContactAngle.h"
#include "droplet_sph/SolverStatus.h"
#include "droplet_sph/SpreadFactor.h"

namespace droplet_sph {

namespace {
constexpr double kDeg = 180.0 / kPi;

// The reconfigure fields of a scene's contact-angle law.
void showWetting(const WettingProps& w, DropletSphConfig& c) {
  const char* laws[] = {"static", "dynamic", "hysteresis", "dynamic_hysteresis"};  // AngleLaw's order
  c.angle_law = laws[static_cast<int>(w.law)];
  c.theta_deg = w.thetaDeg, c.theta_e_deg = w.thetaEDeg, c.theta_a_deg = w.thetaADeg, c.theta_r_deg = w.thetaRDeg;
}

double totalMass(const Solver& s) {
  const Diagnostics d = measure(s);
  return d.massLiquid + d.massGas;
}

// The node's name for log lines ("/ns/droplet_sph").
const char* me() { return ros::this_node::getName().c_str(); }

// A private parameter as a T, or `fallback` when it is unset; a value of another type is a
// one-line error naming the key, the value and the type wanted (an int is taken as a double).
template <class T>
T typedParam(const ros::NodeHandle& pnh, const std::string& key, const T& fallback) {
  using X = XmlRpc::XmlRpcValue;
  X v;
  if (!pnh.getParam(key, v)) return fallback;
  const X::Type type = v.getType();
  if constexpr (std::is_same_v<T, bool>) {
    if (type == X::TypeBoolean) return static_cast<bool>(v);
  } else if constexpr (std::is_same_v<T, int>) {
    if (type == X::TypeInt) return static_cast<int>(v);
  } else if constexpr (std::is_same_v<T, double>) {
    if (type == X::TypeDouble) return static_cast<double>(v);
    if (type == X::TypeInt) return static_cast<int>(v);
  } else {
    static_assert(std::is_same_v<T, std::string>);
    if (type == X::TypeString) return static_cast<std::string>(v);
  }
  std::ostringstream shown;
  if (type == X::TypeString) shown << "'" << static_cast<std::string>(v) << "'";
  else v.write(shown);
  const char* wanted = std::is_same_v<T, bool> ? "true or false" : std::is_same_v<T, int> ? "an integer"
                       : std::is_same_v<T, double> ? "a number" : "a string";
  throw std::runtime_error("parameter ~" + key + " = " + shown.str() + ": expected " + wanted);
}

// ~origin: [x, y, z] of the node's frame in ~parent_frame.
std::vector<double> originParam(const ros::NodeHandle& pnh) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam("origin", v)) return {0.0, 0.0, 0.0};
  std::vector<double> xyz;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeArray && v.size() == 3) {
    for (int i = 0; i < 3; ++i) {
      if (v[i].getType() == XmlRpc::XmlRpcValue::TypeDouble) xyz.push_back(static_cast<double>(v[i]));
      else if (v[i].getType() == XmlRpc::XmlRpcValue::TypeInt) xyz.push_back(static_cast<int>(v[i]));
    }
  }
  if (xyz.size() != 3 || !std::isfinite(xyz[0] + xyz[1] + xyz[2])) {
    std::ostringstream shown;
    v.write(shown);
    throw std::runtime_error("parameter ~origin = " + shown.str() + ": expected [x, y, z], three finite numbers (metres)");
  }
  return xyz;
}

// The one check of a rate (~publish_rate, shared by the parameter and reconfigure; ~clock_rate);
// "" if allowed.
std::string rateError(const std::string& name, double hz) {
  if (hz > 0.0 && hz <= 1000.0) return "";
  return name + " = " + std::to_string(hz) + ": allowed range (0, 1000] Hz";
}

constexpr double kQuietPeriodS = 1.0;  // outside Running: publish on change, else once a second
}  // namespace

const char* DropletSphNode::stateName(State s) {
  switch (s) {
    case State::Idle: return "idle";
    case State::Running: return "running";
    case State::Paused: return "paused";
    case State::Finished: return "finished";
    case State::Failed: return "failed";
  }
  return "?";
}

DropletSphNode::DropletSphNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  const std::string ns = ros::this_node::getNamespace();  // "/" or "/left"
  const std::string scenePath = typedParam<std::string>(pnh, "scene", "");
  const std::string sceneYaml = typedParam<std::string>(pnh, "scene_yaml", "");
  frameId_ = typedParam<std::string>(pnh, "frame_id", ns.size() > 1 ? ns.substr(1) + "/droplet_sph" : "droplet_sph");
  parentFrame_ = typedParam<std::string>(pnh, "parent_frame", "world");
  origin_ = originParam(pnh);
  mirrorSymmetry_ = typedParam(pnh, "mirror_symmetry", true);
  outputDir_ = typedParam<std::string>(pnh, "output_dir", "");
  const std::string dataRoot = typedParam<std::string>(pnh, "data_root", "");
  publishRate_ = typedParam(pnh, "publish_rate", 10.0);
  autostart_ = typedParam(pnh, "autostart", true);
  exitAtEnd_ = typedParam(pnh, "exit_at_end", false);
  checkpointEvery_ = typedParam(pnh, "checkpoint_every", 0.0);
  publishClock_ = typedParam(pnh, "publish_clock", true);
  clockRate_ = typedParam(pnh, "clock_rate", 50.0);
  threads_ = typedParam(pnh, "threads", 0);
  const int maxCloud = typedParam(pnh, "max_cloud_points", 250000);
  if (maxCloud != 0 && !(maxCloud >= 1000 && maxCloud <= 100000000))
    throw std::runtime_error("parameter ~max_cloud_points = " + std::to_string(maxCloud) +
                             ": allowed range [1000, 100000000], or 0 for every particle");
  maxCloudPoints_ = static_cast<size_t>(maxCloud);
  if (!(checkpointEvery_ >= 0.0 && std::isfinite(checkpointEvery_)))
    throw std::runtime_error("parameter ~checkpoint_every = " + std::to_string(checkpointEvery_) +
                             ": allowed range [0, inf) (sim time; 0 = off)");
  checkpoints_ = Schedule(checkpointEvery_);
  checkpoints_.skipPast(0.0);
  for (const auto& [name, hz] : {std::pair<const char*, double>{"publish_rate", publishRate_}, {"clock_rate", clockRate_}})
    if (const std::string e = rateError(name, hz); !e.empty()) throw std::runtime_error("parameter ~" + e);
  snapPeriodS_ = 1.0 / publishRate_;
  if (threads_ < 0 || threads_ > 1024)
    throw std::runtime_error("parameter ~threads = " + std::to_string(threads_) + ": allowed range [0, 1024] (0: OpenMP's default)");
  if (frameId_.empty()) throw std::runtime_error("parameter ~frame_id is empty: give a frame name");
  if (parentFrame_ == frameId_)
    throw std::runtime_error("parameter ~parent_frame = '" + parentFrame_ + "' is ~frame_id itself: give another frame, or \"\" for none");
  if (scenePath.empty() == sceneYaml.empty())
    throw std::runtime_error("give exactly one of the parameters ~scene (a path) or ~scene_yaml (inline YAML)");
  scene_ = scenePath.empty() ? loadSceneText(sceneYaml) : loadSceneFile(scenePath);  // SceneError is one line
  {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path root = !dataRoot.empty() ? fs::path(dataRoot) : !outputDir_.empty() ? fs::path(outputDir_) : fs::current_path();
    if (dataRoot.empty() && !outputDir_.empty()) fs::create_directories(root, ec);  // the recorder makes it anyway
    if (!fs::is_directory(root, ec))
      throw std::runtime_error("parameter ~data_root = '" + root.string() + "': not a folder (service paths are confined to it)");
    dataRoot_ = fs::canonical(root);
  }
  // `rosparam get` shows the parameters in force, defaults included.
  pnh.setParam("frame_id", frameId_), pnh.setParam("parent_frame", parentFrame_);
  {
    XmlRpc::XmlRpcValue xyz;
    for (int i = 0; i < 3; ++i) xyz[i] = origin_[i];
    pnh.setParam("origin", xyz);
  }
  pnh.setParam("mirror_symmetry", mirrorSymmetry_), pnh.setParam("output_dir", outputDir_);
  pnh.setParam("publish_rate", publishRate_), pnh.setParam("autostart", autostart_);
  pnh.setParam("exit_at_end", exitAtEnd_), pnh.setParam("checkpoint_every", checkpointEvery_);
  pnh.setParam("publish_clock", publishClock_), pnh.setParam("clock_rate", clockRate_);
  pnh.setParam("threads", threads_), pnh.setParam("max_cloud_points", maxCloud);
  pnh.setParam("data_root", dataRoot_.string());

  // The solver is built, measured and stepped on one thread, the solver thread: had this
  // thread built it, its OpenMP team would stay beside the solver thread's, libgomp would count
  // more threads than cores and stop spinning at barriers (a futex sleep and wake-up at every
  // parallel region; the cost is in docs/performance.md, from bench/node_overhead.sh).
  std::promise<void> built, go;
  std::future<void> builtDone = built.get_future();
  std::shared_future<void> goSignal = go.get_future().share();
  worker_ = std::thread([this, &built, goSignal] {
    try {
      if (threads_ > 0) omp_set_num_threads(threads_);  // this thread's parallel regions
      solver_ = std::make_unique<Solver>(scene_);
      initialMass_ = totalMass(*solver_);
      if (!outputDir_.empty()) {
        recorder_ = std::make_unique<Recorder>(outputDir_, scene_);
        recorder_->observe(*solver_);
      }
      state_ = autostart_ ? State::Running : State::Idle;
      takeSnapshot(state_, "");
      built.set_value();
    } catch (...) {
      built.set_exception(std::current_exception());
      return;
    }
    goSignal.wait();  // topics and timers first, as before the thread stepped
    if (!quit_) solverLoop();
  });
  try {
    builtDone.get();  // the set-up's exception, if any
    pnh_ = pnh;
    showWetting(scene_.wetting, inForce_);  // live tuning starts from the scene and the parameters
    inForce_.publish_rate = publishRate_, inForce_.paused = !autostart_;
    advertiseAll();
    timer_ = nh.createWallTimer(ros::WallDuration(1.0 / publishRate_), &DropletSphNode::onPublish, this);
    masterWatch_ = nh.createWallTimer(ros::WallDuration(1.0), &DropletSphNode::onMasterWatch, this);
    if (publishClock_) clockTimer_ = nh.createWallTimer(ros::WallDuration(1.0 / clockRate_), &DropletSphNode::onClock, this);
    diagnosedAt_ = ros::WallTime::now();
    diagnosticsTimer_ = nh.createWallTimer(ros::WallDuration(1.0), &DropletSphNode::onDiagnostics, this);
  } catch (...) {
    quit_ = true;
    go.set_value();
    worker_.join();
    throw;
  }
  go.set_value();
  ROS_INFO("%s: scene '%s', %zu fluid + %zu wall particles, publishing at %.1f Hz in frame '%s', %d threads, %s",
           me(), scene_.name.c_str(), solver_->particles().nFluid, solver_->particles().nWall, publishRate_,
           frameId_.c_str(), threads_ > 0 ? threads_ : omp_get_max_threads(),
           ros::Time::isSimTime() ? "stamps in sim time (use_sim_time)" : "stamps in wall time");
  for (const std::string& note : {angleRangeNote(scene_.wetting), backgroundNote(scene_), kernelNote(scene_), capBaseNote(scene_)})
    if (!note.empty()) ROS_WARN("%s: %s", me(), note.c_str());
}

DropletSphNode::~DropletSphNode() {
  quit_ = true;
  if (worker_.joinable()) worker_.join();
  // A run neither finished nor failed ends as a stop (SIGINT, SIGTERM, a launch shutdown,
  // rosnode kill): its last state and summary.json stay on disk.
  if (recorder_ && state_ != State::Finished && state_ != State::Failed) {
    try {
      recorder_->recordNow(*solver_);
      recorder_->writeSummary(*solver_, "stopped", "");
      ROS_INFO("%s: stopped at t = %g; summary in %s", me(), solver_->time(), recorder_->outDir().c_str());
    } catch (const std::exception& e) {
      ROS_ERROR("%s: could not record the stopped run: %s", me(), e.what());
    }
  }
}

// ------------------------------------------------------------------ solver thread

void DropletSphNode::solverLoop() {
  using clock = std::chrono::steady_clock;
  auto lastSnap = clock::now(), rateStart = clock::now();
  long rateSteps = 0;
  double rateSim = 0.0, stepsPerS = 0.0, rtf = 0.0;
  State snapped = state_;  // the state of the last snapshot: a new state is shown at once
  while (!quit_) {
    State state;
    std::string error;
    bool stepping;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      try {
        if (pendingScene_) {
          scene_ = *pendingScene_;
          pendingScene_.reset();
          resetRequested_ = true;
        }
        if (resetRequested_) {
          resetRequested_ = false;  // first: a failure below must not retry every loop
          // The run so far keeps its record; the new one records to the next folder.
          if (recorder_ && state_ != State::Finished && state_ != State::Failed) {
            recorder_->recordNow(*solver_);
            recorder_->writeSummary(*solver_, "reset", "");
          }
          solver_ = std::make_unique<Solver>(scene_);
          if (pendingState_) solver_->restore(*pendingState_), pendingState_.reset();
          initialMass_ = totalMass(*solver_);
          checkpoints_.skipPast(solver_->time());
          if (recorder_) {
            recorder_.reset();  // if the next folder cannot be opened, recording stops (last_error)
            recorder_ = std::make_unique<Recorder>(outputDir_ + "/reset_" + std::to_string(++resets_), scene_);
            recorder_->observe(*solver_);
          }
          if (state_ == State::Finished || state_ == State::Failed) state_ = startState();
          simTime_ = solver_->time();
          lastError_.clear();
          lastSnap = clock::time_point{};  // publish the reset state at once
        }
        if (checkpointRequest_) {
          try {
            if (!recorder_) throw std::runtime_error("recording has stopped (see last_error): no folder to write to");
            const std::string path = std::filesystem::absolute(recorder_->outDir() + "/checkpoint.h5").string();
            writeCheckpoint(*solver_, path);
            checkpointRequest_->set_value(path + " (t = " + std::to_string(solver_->time()) + ", step " +
                                          std::to_string(solver_->stepCount()) + ")");
          } catch (...) {
            checkpointRequest_->set_exception(std::current_exception());
          }
          checkpointRequest_.reset();
        }
        if (pendingAngle_) {
          const AngleChange change = *pendingAngle_;
          pendingAngle_.reset();
          // The scene a reset starts from keeps the law in force (a finished run's too).
          WettingProps& w = scene_.wetting;
          w.law = change.law;
          switch (change.law) {
            case WettingProps::AngleLaw::Static:
              solver_->setContactAngle(change.theta), w.thetaDeg = change.theta * kDeg;
              break;
            case WettingProps::AngleLaw::Kistler:
              solver_->setDynamicContactAngle(change.theta), w.thetaEDeg = change.theta * kDeg;
              break;
            case WettingProps::AngleLaw::Hysteresis:
            case WettingProps::AngleLaw::KistlerHysteresis:
              solver_->setHysteresis(change.thetaR, change.thetaA, change.law == WettingProps::AngleLaw::KistlerHysteresis);
              w.thetaRDeg = change.thetaR * kDeg, w.thetaADeg = change.thetaA * kDeg;
              break;
          }
        }
      } catch (const std::exception& e) {
        lastError_ = e.what();
      }
      if ((state_ == State::Running || stepBudget_ > 0) && reachedEnd())
        state_ = State::Finished, stepBudget_ = 0;
      stepping = state_ == State::Running ||
                 (stepBudget_ > 0 && state_ != State::Finished && state_ != State::Failed);
      state = state_;
      error = lastError_;
    }
    if (stepping) {
      try {
        const double t0 = solver_->time();
        solver_->step();
        simTime_ = solver_->time();
        if (recorder_) {
          recorder_->observe(*solver_);
          // Periodic checkpoints next to the run's record (droplet_sph_run --restart reads them).
          if (checkpoints_.due(solver_->time()))
            writeCheckpoint(*solver_, recorder_->outDir() + "/checkpoint.h5");
        }
        ++rateSteps, rateSim += solver_->time() - t0;
      } catch (const BlowUpError& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        state_ = State::Failed, stepBudget_ = 0, lastError_ = e.what();
        state = state_, error = lastError_;
        if (recorder_) {  // the last (bad) state and the reason stay on disk
          try {
            recorder_->recordNow(*solver_);
            recorder_->writeSummary(*solver_, "failed", e.what());
          } catch (const std::exception& io) {
            ROS_ERROR("%s: could not record the failed run: %s", me(), io.what());
          }
        }
        ROS_ERROR("%s: %s (paused; reset or load a scene)", me(), e.what());
      } catch (const std::exception& e) {  // output (HDF5, disk): pause, keep serving
        std::lock_guard<std::mutex> lock(mutex_);
        state_ = State::Paused, stepBudget_ = 0, lastError_ = std::string("output failed: ") + e.what();
        state = state_, error = lastError_;
        ROS_ERROR("%s: %s (paused)", me(), lastError_.c_str());
      }
      std::lock_guard<std::mutex> lock(mutex_);
      if (stepBudget_ > 0 && --stepBudget_ == 0 && state_ != State::Failed) state_ = State::Paused;
      if (reachedEnd() && state_ == State::Running) {
        state_ = State::Finished;
        if (recorder_) {
          try {
            recorder_->recordNow(*solver_);
            recorder_->writeSummary(*solver_, "finished", "");
          } catch (const std::exception& e) {
            lastError_ = std::string("output failed: ") + e.what();
            ROS_ERROR("%s: %s", me(), lastError_.c_str());
          }
        }
      }
      state = state_;
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    const auto now = clock::now();
    const double window = std::chrono::duration<double>(now - rateStart).count();
    if (window >= 1.0) {
      stepsPerS = rateSteps / window, rtf = rateSim / window;
      rateSteps = 0, rateSim = 0.0, rateStart = now;
    }
    // A fresh state for each publication (the timer and this loop drift apart by at most one
    // period); each snapshot measures the drop (Diagnostics) on this thread.
    if (now - lastSnap >= std::chrono::duration<double>(snapPeriodS_.load()) || state != snapped) {
      lastSnap = now, snapped = state;
      {
        std::lock_guard<std::mutex> lock(snapMutex_);
        snap_.stepsPerS = stepsPerS;
        snap_.realTimeFactor = rtf;
      }
      takeSnapshot(state, error);
      if (state == State::Finished && exitAtEnd_) {
        std::this_thread::sleep_for(std::chrono::duration<double>(2.0 * snapPeriodS_.load()));  // let it publish
        ROS_INFO("%s: finished at t = %g (exit_at_end)", me(), solver_->time());
        ros::shutdown();
        return;
      }
    }
  }
}

void DropletSphNode::takeSnapshot(State state, const std::string& error) {
  // The cloud holds each particle once per image (2^planes): the limit is on its points.
  const std::vector<MirrorPlane> mirrors = mirrorSymmetry_ ? mirrorPlanes(scene_) : std::vector<MirrorPlane>{};
  Frame frame = makeFrame(*solver_, maxCloudPoints_ >> mirrors.size());
  const Diagnostics diag = measure(*solver_);
  std::lock_guard<std::mutex> lock(snapMutex_);
  snap_.frame = std::move(frame);
  snap_.diag = diag;
  snap_.state = state;
  snap_.dt = solver_->dt();
  snap_.fluid = solver_->particles().nFluid;
  snap_.massDrift = initialMass_ > 0 ? (diag.massLiquid + diag.massGas - initialMass_) / initialMass_ : 0.0;
  snap_.lastError = error;
  snap_.sceneText = scene_.text;
  snap_.mirrors = mirrors;
  snap_.scale = std::max(scene_.width(), scene_.height());
  snap_.outlines = bodyOutlines(scene_);
}

// ------------------------------------------------------------------ registration

void DropletSphNode::advertiseAll() {
  std::lock_guard<std::mutex> lock(registrationMutex_);
  // Old handles first: a topic still advertised by this node would not be registered again.
  // Shutting one down waits for its running callbacks, so no other lock is held meanwhile.
  for (ros::Publisher* p : {&particlesPub_, &anglePub_, &spreadPub_, &statusPub_, &markersPub_, &clockPub_, &diagnosticsPub_})
    p->shutdown();
  for (ros::ServiceServer& s : services_) s.shutdown();
  services_.clear();
  std::unique_ptr<dynamic_reconfigure::Server<DropletSphConfig>> old;
  {
    boost::recursive_mutex::scoped_lock reconfigureLock(reconfigureMutex_);
    old = std::move(reconfigure_);
  }
  old.reset();
  staticTf_.reset();
  particlesPub_ = pnh_.advertise<sensor_msgs::PointCloud2>("particles", 2);
  anglePub_ = pnh_.advertise<ContactAngle>("contact_angle", 10);
  spreadPub_ = pnh_.advertise<SpreadFactor>("spread_factor", 10);
  statusPub_ = pnh_.advertise<SolverStatus>("status", 10);
  markersPub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 2);
  if (publishClock_) clockPub_ = pnh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  diagnosticsPub_ = pnh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  if (!parentFrame_.empty()) {  // so that rviz's fixed frame (world) has our frame: no TF warning
    staticTf_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
    geometry_msgs::TransformStamped tf;
    tf.header.stamp = ros::Time::now();
    tf.header.frame_id = parentFrame_;
    tf.child_frame_id = frameId_;
    tf.transform.translation.x = origin_[0], tf.transform.translation.y = origin_[1], tf.transform.translation.z = origin_[2];
    tf.transform.rotation.w = 1.0;
    staticTf_->sendTransform(tf);
  }
  services_.push_back(pnh_.advertiseService("set_contact_angle", &DropletSphNode::onSetContactAngle, this));
  services_.push_back(pnh_.advertiseService("control", &DropletSphNode::onControl, this));
  services_.push_back(pnh_.advertiseService("load_scene", &DropletSphNode::onLoadScene, this));
  services_.push_back(pnh_.advertiseService("save_snapshot", &DropletSphNode::onSaveSnapshot, this));
  services_.push_back(pnh_.advertiseService("load_checkpoint", &DropletSphNode::onLoadCheckpoint, this));
  // std_srvs beside ~control, with gazebo's names as aliases.
  for (const auto& [command, names] : {std::pair<std::string, std::vector<std::string>>{"pause", {"pause", "pause_physics"}},
                                       {"resume", {"unpause", "unpause_physics"}},
                                       {"reset", {"reset", "reset_simulation"}}}) {
    for (const std::string& name : names) {
      const std::string c = command;
      services_.push_back(pnh_.advertiseService<std_srvs::Empty::Request, std_srvs::Empty::Response>(
          name, [this, c](std_srvs::Empty::Request& q, std_srvs::Empty::Response& r) { return onEmptyControl(c, q, r); }));
    }
  }
  services_.push_back(pnh_.advertiseService("step", &DropletSphNode::onStepOnce, this));
  services_.push_back(pnh_.advertiseService("write_checkpoint", &DropletSphNode::onWriteCheckpoint, this));
  boost::recursive_mutex::scoped_lock reconfigureLock(reconfigureMutex_);
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<DropletSphConfig>>(reconfigureMutex_, pnh_);
  reconfigure_->updateConfig(inForce_);
  reconfigure_->setCallback([this](DropletSphConfig& c, uint32_t level) { onReconfigure(c, level); });
}

void DropletSphNode::onMasterWatch(const ros::WallTimerEvent&) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getPid", args, result, payload, false) || payload.getType() != XmlRpc::XmlRpcValue::TypeInt) {
    if (!masterLost_) ROS_WARN("%s: the master at %s is gone; the run goes on", me(), ros::master::getURI().c_str());
    masterLost_ = true;
    return;
  }
  const int pid = static_cast<int>(payload);
  if (masterPid_ != 0 && (pid != masterPid_ || masterLost_)) {
    advertiseAll();
    ROS_WARN("%s: a new master (pid %d): topics, services and the reconfigure server registered again", me(), pid);
  }
  masterPid_ = pid, masterLost_ = false;
}

// ------------------------------------------------------------------ publishing

ros::Time DropletSphNode::stampOf(double simTime) const {
  return ros::Time::isSimTime() ? ros::Time(simTime) : ros::Time(ros::WallTime::now().toSec());
}

void DropletSphNode::onPublish(const ros::WallTimerEvent&) {
  std::lock_guard<std::mutex> registration(registrationMutex_);
  Snapshot s;
  {
    std::lock_guard<std::mutex> lock(snapMutex_);
    s = snap_;
  }
  // Running: every period. Otherwise only what changed, and once a second for late subscribers.
  const ros::WallTime now = ros::WallTime::now();
  const bool changed = s.diag.step != shown_.step || s.state != shown_.state || s.lastError != shown_.error ||
                       !(s.diag.thetaDDeg == shown_.thetaDDeg || (std::isnan(s.diag.thetaDDeg) && std::isnan(shown_.thetaDDeg)));
  if (s.state != State::Running && !changed && (now - shown_.at).toSec() < kQuietPeriodS) return;
  if (s.state != shown_.state) {  // reconfigure's paused field follows the state
    const bool paused = s.state != State::Running;
    showInReconfigure([&](DropletSphConfig& c) { c.paused = paused; });
  }
  shown_ = Shown{s.diag.step, s.state, s.diag.thetaDDeg, s.lastError, now};
  if (s.state == State::Running) ++publications_;
  std_msgs::Header header;
  header.stamp = stampOf(s.diag.time);
  header.frame_id = frameId_;
  particlesPub_.publish(toPointCloud2(s.frame, frameId_, header.stamp, s.mirrors));
  markersPub_.publish(toMarkers(s.diag, s.mirrors, s.outlines, s.scale, frameId_, header.stamp));
  ContactAngle angle;
  angle.header = header;
  angle.sim_time = s.diag.time;
  angle.fit_deg = s.diag.contactAngleFitDeg;
  angle.left_local_deg = s.diag.contactAngleLeftDeg;
  angle.right_local_deg = s.diag.contactAngleRightDeg;
  angle.theta_d_deg = s.diag.thetaDDeg;
  angle.theta_a_deg = s.diag.thetaAdvancingDeg;
  angle.theta_r_deg = s.diag.thetaRecedingDeg;
  anglePub_.publish(angle);
  SpreadFactor spread;
  spread.header = header;
  spread.sim_time = s.diag.time;
  spread.spread_factor = s.diag.spreadFactor;
  spread.contact_line_speed = s.diag.contactLineSpeed;
  spreadPub_.publish(spread);
  SolverStatus status;
  status.header = header;
  status.state = stateName(s.state);
  status.sim_time = s.diag.time;
  status.step = static_cast<uint64_t>(s.diag.step);
  status.dt = s.dt;
  status.particles = static_cast<uint32_t>(s.frame.x.size());
  status.fluid_particles = static_cast<uint32_t>(s.fluid);
  status.steps_per_s = s.stepsPerS;
  status.real_time_factor = s.realTimeFactor;
  status.mass_drift_rel = s.massDrift;
  status.last_error = s.lastError;
  statusPub_.publish(status);
}

void DropletSphNode::onClock(const ros::WallTimerEvent&) {
  const double t = simTime_.load();
  if (t <= 0.0) return;  // from the first step on: a clock at 0 reads as "no time yet"
  rosgraph_msgs::Clock clock;
  clock.clock = ros::Time(t);
  std::lock_guard<std::mutex> registration(registrationMutex_);
  clockPub_.publish(clock);
}

void DropletSphNode::onDiagnostics(const ros::WallTimerEvent&) {
  std::lock_guard<std::mutex> registration(registrationMutex_);
  Health h;
  {  // the snapshot's numbers, not its frame (every particle)
    std::lock_guard<std::mutex> lock(snapMutex_);
    h.state = stateName(snap_.state);
    h.simTime = snap_.diag.time;
    h.step = snap_.diag.step;
    h.realTimeFactor = snap_.realTimeFactor, h.stepsPerS = snap_.stepsPerS;
    h.massDrift = snap_.massDrift, h.densityDeviation = snap_.diag.maxDensityDev;
    h.lastError = snap_.lastError;
  }
  const ros::WallTime now = ros::WallTime::now();
  h.publishRateAsked = publishRate_;
  h.publishRate = (publications_ - publicationsSeen_) / std::max(1e-9, (now - diagnosedAt_).toSec());
  publicationsSeen_ = publications_, diagnosedAt_ = now;
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = stampOf(h.simTime);
  array.status.push_back(toDiagnosticStatus(h, ros::this_node::getName()));
  diagnosticsPub_.publish(array);
}

// ------------------------------------------------------------------ services

bool DropletSphNode::onSetContactAngle(SetContactAngle::Request& req, SetContactAngle::Response& res) {
  applyAngle(req, res);
  if (res.success) {
    showInReconfigure([&](DropletSphConfig& c) {
      c.angle_law = req.mode.empty() ? "static" : req.mode;
      if (c.angle_law == "static") c.theta_deg = req.theta_deg;
      if (c.angle_law == "dynamic") c.theta_e_deg = req.theta_e_deg;
      if (c.angle_law == "hysteresis" || c.angle_law == "dynamic_hysteresis")
        c.theta_a_deg = req.theta_a_deg, c.theta_r_deg = req.theta_r_deg;
    });
  }
  return true;
}

void DropletSphNode::applyAngle(const SetContactAngle::Request& req, SetContactAngle::Response& res) {
  res.success = false;
  const bool hysteresis = req.mode == "hysteresis" || req.mode == "dynamic_hysteresis";
  auto outside = [](double v) { return !std::isfinite(v) || v <= 0.0 || v >= 180.0; };
  if (!req.mode.empty() && req.mode != "static" && req.mode != "dynamic" && !hysteresis) {
    res.message = "mode = '" + req.mode + "': allowed static, dynamic, hysteresis, dynamic_hysteresis";
  } else if (req.mode == "dynamic" && outside(req.theta_e_deg)) {
    res.message = "theta_e_deg = " + std::to_string(req.theta_e_deg) + ": allowed range (0, 180)";
  } else if (hysteresis && outside(req.theta_a_deg)) {
    res.message = "theta_a_deg = " + std::to_string(req.theta_a_deg) + ": allowed range (0, 180)";
  } else if (hysteresis && (outside(req.theta_r_deg) || req.theta_r_deg > req.theta_a_deg)) {
    res.message = "theta_r_deg = " + std::to_string(req.theta_r_deg) + ": allowed range (0, theta_a_deg = " +
                  std::to_string(req.theta_a_deg) + "]";
  } else if (!hysteresis && req.mode != "dynamic" && outside(req.theta_deg)) {
    res.message = "theta_deg = " + std::to_string(req.theta_deg) + ": allowed range (0, 180)";
  } else {
    std::lock_guard<std::mutex> lock(mutex_);
    const Scene& scene = pendingScene_ ? *pendingScene_ : scene_;
    if (scene.wetting.model != WettingProps::Model::Corrected) {
      res.message = "this scene's wetting model is not 'corrected': theta_D cannot be set";
      return;
    }
    if (hysteresis && scene.wetting.closure != WettingProps::Closure::LineForce) {
      res.message = "mode = '" + req.mode + "' needs the scene's wetting.closure: line_force (this scene's is eq12)";
      return;
    }
    WettingProps asked = scene.wetting;
    if (hysteresis) {
      asked.law = req.mode == "hysteresis" ? WettingProps::AngleLaw::Hysteresis : WettingProps::AngleLaw::KistlerHysteresis;
      asked.thetaADeg = req.theta_a_deg, asked.thetaRDeg = req.theta_r_deg;
      pendingAngle_ = AngleChange{asked.law, NAN, req.theta_r_deg / kDeg, req.theta_a_deg / kDeg};
      res.message = std::string(req.mode == "hysteresis" ? "hysteresis" : "hysteresis with Kistler's law") +
                    " between theta_r = " + std::to_string(req.theta_r_deg) + " and theta_a = " +
                    std::to_string(req.theta_a_deg) + " degrees from the next step";
    } else {
      const bool dynamic = req.mode == "dynamic";
      asked.law = dynamic ? WettingProps::AngleLaw::Kistler : WettingProps::AngleLaw::Static;
      (dynamic ? asked.thetaEDeg : asked.thetaDeg) = dynamic ? req.theta_e_deg : req.theta_deg;
      pendingAngle_ = AngleChange{asked.law, (dynamic ? req.theta_e_deg : req.theta_deg) / kDeg, NAN, NAN};
      res.message = dynamic ? "theta_D by Kistler's law around theta_e = " + std::to_string(req.theta_e_deg) +
                                  " degrees from the next step"
                            : "theta_D = " + std::to_string(req.theta_deg) + " degrees from the next step";
    }
    res.success = true;
    if (state_ == State::Finished || state_ == State::Failed)
      res.message += std::string("; the run is ") + stateName(state_) + ": in force from the reset on";
    Scene askedScene = scene;
    askedScene.wetting = asked;
    for (const std::string& note : {angleRangeNote(asked), capBaseNote(askedScene)}) {
      if (note.empty()) continue;
      res.message += "; note: " + note;
      ROS_WARN("%s: %s", me(), note.c_str());
    }
  }
}

bool DropletSphNode::onControl(Control::Request& req, Control::Response& res) {
  applyControl(req, res);
  if (res.success && (req.command == "pause" || req.command == "start" || req.command == "resume"))
    showInReconfigure([&](DropletSphConfig& c) { c.paused = req.command == "pause"; });
  return true;
}

bool DropletSphNode::control(const std::string& command, uint32_t steps, std::string& message) {
  Control::Request req;
  Control::Response res;
  req.command = command, req.steps = steps;
  onControl(req, res);
  message = res.message;
  return res.success;
}

void DropletSphNode::applyControl(const Control::Request& req, Control::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  res.success = transition(req.command, req.steps, res.message);
}

bool DropletSphNode::transition(const std::string& c, uint32_t steps, std::string& message) {
  const bool over = state_ == State::Finished || state_ == State::Failed;
  const std::string refused = std::string("state is ") + stateName(state_) + ": reset or load a scene first";
  if (c == "start" || c == "resume") {
    if (over) return message = refused, false;
    state_ = State::Running, stepBudget_ = 0;
    message = "running";
  } else if (c == "pause") {
    if (over) return message = refused, false;
    state_ = State::Paused, stepBudget_ = 0;
    message = "paused";
  } else if (c == "step") {
    if (steps < 1 || steps > 1000000)
      return message = "steps = " + std::to_string(steps) + ": allowed range [1, 1000000]", false;
    if (over) return message = refused, false;
    state_ = State::Paused, stepBudget_ = steps;
    message = "stepping " + std::to_string(steps) + (steps == 1 ? " step" : " steps") + ", then paused";
  } else if (c == "reset") {
    resetRequested_ = true, stepBudget_ = 0;
    if (over) state_ = startState();
    message = std::string("reset to t = 0, ") + stateName(state_);
  } else {
    return message = "command = '" + c + "': allowed start, pause, resume, step, reset", false;
  }
  return true;
}

bool DropletSphNode::onEmptyControl(const std::string& command, std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::string message;
  const bool applied = control(command, 0, message);
  // std_srvs/Empty has no reply: a refusal is the call's failure, its reason in the log.
  if (!applied) ROS_WARN("%s: %s refused: %s", me(), command.c_str(), message.c_str());
  return applied;
}

bool DropletSphNode::onStepOnce(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  res.success = control("step", 1, res.message);
  return true;
}

bool DropletSphNode::onWriteCheckpoint(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  res.success = false;
  if (outputDir_.empty()) {
    res.message = "no ~output_dir: a checkpoint is written next to the run's record (set ~output_dir)";
    return true;
  }
  std::future<std::string> written;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (state_ == State::Failed) {
      res.message = "state is failed: a blown-up state is not worth continuing (reset or load a scene)";
      return true;
    }
    checkpointRequest_.emplace();
    written = checkpointRequest_->get_future();
  }
  // The solver thread writes it between two steps (Checkpoint.hpp: atomically).
  if (written.wait_for(std::chrono::seconds(60)) != std::future_status::ready) {
    res.message = "no checkpoint within 60 s (a step that long?)";
    return true;
  }
  try {
    res.message = "wrote " + written.get();
    res.success = true;
  } catch (const std::exception& e) {
    res.message = std::string("checkpoint failed: ") + e.what();
  }
  return true;
}

void DropletSphNode::onReconfigure(DropletSphConfig& config, uint32_t level) {
  boost::recursive_mutex::scoped_lock lock(reconfigureMutex_);
  if (level == ~0u) {  // the server's first call: show what is in force, change nothing
    config = inForce_;
    return;
  }
  constexpr uint32_t kAngle = 1, kRate = 2, kPause = 4;  // as in cfg/DropletSph.cfg
  if (level & kAngle) {
    SetContactAngle::Request req;
    SetContactAngle::Response res;
    req.mode = config.angle_law, req.theta_deg = config.theta_deg, req.theta_e_deg = config.theta_e_deg;
    req.theta_a_deg = config.theta_a_deg, req.theta_r_deg = config.theta_r_deg;
    applyAngle(req, res);
    if (res.success) {
      ROS_INFO("%s: reconfigure: %s", me(), res.message.c_str());
      inForce_.angle_law = config.angle_law, inForce_.theta_deg = config.theta_deg;
      inForce_.theta_e_deg = config.theta_e_deg, inForce_.theta_a_deg = config.theta_a_deg;
      inForce_.theta_r_deg = config.theta_r_deg;
    } else {
      ROS_WARN("%s: reconfigure refused: %s (reconfigure clamps a value to [0, 180] first)", me(), res.message.c_str());
    }
  }
  if (level & kRate) {
    if (const std::string e = rateError("publish_rate", config.publish_rate); !e.empty()) {
      ROS_WARN("%s: reconfigure refused: %s", me(), e.c_str());
    } else {
      publishRate_ = config.publish_rate;
      snapPeriodS_ = 1.0 / publishRate_;
      timer_.setPeriod(ros::WallDuration(1.0 / publishRate_));
      inForce_.publish_rate = publishRate_;
    }
  }
  if (level & kPause) {
    Control::Request req;
    Control::Response res;
    req.command = config.paused ? "pause" : "resume";
    applyControl(req, res);  // the same state machine as ~control
    if (res.success)
      inForce_.paused = config.paused;
    else
      ROS_WARN("%s: reconfigure refused: %s", me(), res.message.c_str());
  }
  config = inForce_;  // what was refused returns to the value in force
}

void DropletSphNode::showInReconfigure(const std::function<void(DropletSphConfig&)>& change) {
  boost::recursive_mutex::scoped_lock lock(reconfigureMutex_);
  change(inForce_);
  if (reconfigure_) reconfigure_->updateConfig(inForce_);
}

std::string DropletSphNode::queueScene(std::unique_ptr<Scene> scene, std::optional<SolverState> state) {
  std::string notes;
  for (const std::string& note : {angleRangeNote(scene->wetting), backgroundNote(*scene), kernelNote(*scene), capBaseNote(*scene)}) {
    if (note.empty()) continue;
    notes += "; note: " + note;
    ROS_WARN("%s: scene '%s': %s", me(), scene->name.c_str(), note.c_str());
  }
  const WettingProps wetting = scene->wetting;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pendingScene_ = std::move(scene);
    pendingState_ = std::move(state);
  }
  showInReconfigure([&](DropletSphConfig& c) { showWetting(wetting, c); });
  return notes;
}

bool DropletSphNode::onLoadScene(LoadScene::Request& req, LoadScene::Response& res) {
  res.success = false;
  if (req.path.empty() == req.yaml.empty()) {
    res.message = "give exactly one of path or yaml";
    return true;
  }
  try {
    const std::string path = req.path.empty() ? std::string() : confined(req.path);
    auto scene = std::make_unique<Scene>(path.empty() ? loadSceneText(req.yaml) : loadSceneFile(path));
    Solver probe(*scene);  // a scene that cannot even start is refused here
    res.message = "loaded scene '" + scene->name + "' (" + std::to_string(probe.particles().nFluid) + " fluid particles)";
    res.message += queueScene(std::move(scene), std::nullopt);  // a fresh start
    res.success = true;
    pnh_.setParam("scene", path);
    pnh_.deleteParam("checkpoint");
    pnh_.setParam("scene_yaml", req.yaml);
  } catch (const std::exception& e) {
    res.message = e.what();
  }
  return true;
}

bool DropletSphNode::onLoadCheckpoint(LoadCheckpoint::Request& req, LoadCheckpoint::Response& res) {
  res.success = false;
  try {
    const std::string path = confined(req.path);
    Checkpoint c = readCheckpoint(path);
    Solver probe(c.scene);
    probe.restore(c.state);  // a state that does not fit its scene is refused here
    res.message = "continuing scene '" + c.scene.name + "' from " + path + " at t = " +
                  std::to_string(probe.time()) + ", step " + std::to_string(probe.stepCount());
    res.message += queueScene(std::make_unique<Scene>(std::move(c.scene)), std::move(c.state));
    res.success = true;
    pnh_.setParam("scene", std::string()), pnh_.setParam("scene_yaml", std::string());
    pnh_.setParam("checkpoint", path);
  } catch (const std::exception& e) {
    res.message = e.what();  // each names the file
  }
  return true;
}

bool DropletSphNode::onSaveSnapshot(SaveSnapshot::Request& req, SaveSnapshot::Response& res) {
  res.success = false;
  if (req.path.empty()) {
    res.message = "path is empty";
    return true;
  }
  Frame frame;
  std::string sceneText;
  {
    std::lock_guard<std::mutex> lock(snapMutex_);
    frame = snap_.frame;
    sceneText = snap_.sceneText;
  }
  try {
    const std::string path = confined(req.path, true, req.overwrite);
    if (std::filesystem::path(path).extension() == ".xdmf")
      throw std::runtime_error("path = '" + req.path + "': give the .h5 name (the .xdmf index is written beside it)");
    H5Output out(path, sceneText);
    out.writeFrame(frame);
    res.success = true;
    res.message = "wrote " + path + " and " + xdmfPathFor(path).string() + " (t = " + std::to_string(frame.time) + ", " +
                  std::to_string(frame.x.size()) + " particles)";
  } catch (const std::exception& e) {
    res.message = e.what();
  }
  return true;
}

std::string DropletSphNode::confined(const std::string& asked, bool write, bool overwrite) const {
  namespace fs = std::filesystem;
  if (asked.empty()) throw std::runtime_error("path is empty");
  const fs::path p = fs::path(asked).is_absolute() ? fs::path(asked) : dataRoot_ / asked;
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(p, ec);  // .. and every existing symlink resolved
  if (ec) throw std::runtime_error("path = '" + asked + "': " + ec.message());
  const auto [rootEnd, at] = std::mismatch(dataRoot_.begin(), dataRoot_.end(), resolved.begin(), resolved.end());
  if (rootEnd != dataRoot_.end() || at == resolved.end())
    throw std::runtime_error("path = '" + asked + "' resolves to " + resolved.string() + ", outside ~data_root = " +
                             dataRoot_.string() + " (service paths are confined to it)");
  if (write && fs::exists(resolved, ec) && !overwrite)
    throw std::runtime_error("path = '" + asked + "': " + resolved.string() + " exists (set overwrite: true to replace it)");
  if (write && fs::exists(xdmfPathFor(resolved.string()), ec) && !overwrite)
    throw std::runtime_error("path = '" + asked + "': its index " + xdmfPathFor(resolved.string()).string() +
                             " exists (set overwrite: true to replace it)");
  return resolved.string();
}

}  // namespace droplet_sph
