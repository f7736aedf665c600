#include "droplet_sph/ros/DropletSphNode.hpp"

#include "droplet_sph/core/Analysis.hpp"
#include "droplet_sph/core/Checkpoint.hpp"
#include "droplet_sph/core/Wetting.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>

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
  std::string scenePath, sceneYaml;
  pnh.param<std::string>("scene", scenePath, "");
  pnh.param<std::string>("scene_yaml", sceneYaml, "");
  pnh.param<std::string>("frame_id", frameId_, "droplet_sph");
  pnh.param<std::string>("parent_frame", parentFrame_, "world");
  pnh.param("mirror_symmetry", mirrorSymmetry_, true);
  pnh.param<std::string>("output_dir", outputDir_, "");
  pnh.param("publish_rate", publishRate_, 10.0);
  pnh.param("autostart", autostart_, true);
  pnh.param("exit_at_end", exitAtEnd_, false);
  pnh.param("checkpoint_every", checkpointEvery_, 0.0);
  int maxCloud = 250000;
  pnh.param("max_cloud_points", maxCloud, maxCloud);
  if (maxCloud != 0 && !(maxCloud >= 1000 && maxCloud <= 100000000))
    throw std::runtime_error("parameter ~max_cloud_points = " + std::to_string(maxCloud) +
                             ": allowed range [1000, 100000000], or 0 for every particle");
  maxCloudPoints_ = static_cast<size_t>(maxCloud);
  if (!(checkpointEvery_ >= 0.0 && std::isfinite(checkpointEvery_)))
    throw std::runtime_error("parameter ~checkpoint_every = " + std::to_string(checkpointEvery_) +
                             ": allowed range [0, inf) (sim time; 0 = off)");
  checkpoints_ = Schedule(checkpointEvery_);
  checkpoints_.skipPast(0.0);
  if (!(publishRate_ > 0.0 && publishRate_ <= 1000.0))
    throw std::runtime_error("parameter ~publish_rate = " + std::to_string(publishRate_) + ": allowed range (0, 1000] Hz");
  snapPeriodS_ = 1.0 / publishRate_;
  if (frameId_.empty()) throw std::runtime_error("parameter ~frame_id is empty: give a frame name");
  if (parentFrame_ == frameId_)
    throw std::runtime_error("parameter ~parent_frame = '" + parentFrame_ + "' is ~frame_id itself: give another frame, or \"\" for none");
  if (scenePath.empty() == sceneYaml.empty())
    throw std::runtime_error("give exactly one of the parameters ~scene (a path) or ~scene_yaml (inline YAML)");
  scene_ = scenePath.empty() ? loadSceneText(sceneYaml) : loadSceneFile(scenePath);  // SceneError is one line

  // The solver is built, measured and stepped on one thread, the solver thread: had this
  // thread built it, its OpenMP team would stay beside the solver thread's, libgomp would count
  // more threads than cores and stop spinning at barriers (a futex sleep and wake-up at every
  // parallel region: the node ran at 0.64-0.72 of the CLI's throughput, bench/node_overhead.sh).
  std::promise<void> built, go;
  std::future<void> builtDone = built.get_future();
  std::shared_future<void> goSignal = go.get_future().share();
  worker_ = std::thread([this, &built, goSignal] {
    try {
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
  } catch (...) {
    quit_ = true;
    go.set_value();
    worker_.join();
    throw;
  }
  go.set_value();
  ROS_INFO("droplet_sph_node: scene '%s', %zu fluid + %zu wall particles, publishing at %.1f Hz in frame '%s'",
           scene_.name.c_str(), solver_->particles().nFluid, solver_->particles().nWall, publishRate_,
           frameId_.c_str());
  for (const std::string& note : {angleRangeNote(scene_.wetting), backgroundNote(scene_), kernelNote(scene_), capBaseNote(scene_)})
    if (!note.empty()) ROS_WARN("droplet_sph_node: %s", note.c_str());
}

DropletSphNode::~DropletSphNode() {
  quit_ = true;
  if (worker_.joinable()) worker_.join();
}

// ------------------------------------------------------------------ solver thread

void DropletSphNode::solverLoop() {
  using clock = std::chrono::steady_clock;
  auto lastSnap = clock::now(), rateStart = clock::now();
  long rateSteps = 0;
  double rateSim = 0.0, stepsPerS = 0.0, rtf = 0.0;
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
          if (state_ == State::Finished || state_ == State::Failed) state_ = State::Paused;
          lastError_.clear();
          lastSnap = clock::time_point{};  // publish the reset state at once
        }
        if (pendingAngle_) {
          const AngleChange change = *pendingAngle_;
          pendingAngle_.reset();
          switch (change.law) {
            case WettingProps::AngleLaw::Static: solver_->setContactAngle(change.theta); break;
            case WettingProps::AngleLaw::Kistler: solver_->setDynamicContactAngle(change.theta); break;
            case WettingProps::AngleLaw::Hysteresis:
            case WettingProps::AngleLaw::KistlerHysteresis:
              solver_->setHysteresis(change.thetaR, change.thetaA, change.law == WettingProps::AngleLaw::KistlerHysteresis);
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
            ROS_ERROR("droplet_sph_node: could not record the failed run: %s", io.what());
          }
        }
        ROS_ERROR("droplet_sph_node: %s (paused; reset or load a scene)", e.what());
      } catch (const std::exception& e) {  // output (HDF5, disk): pause, keep serving
        std::lock_guard<std::mutex> lock(mutex_);
        state_ = State::Paused, stepBudget_ = 0, lastError_ = std::string("output failed: ") + e.what();
        state = state_, error = lastError_;
        ROS_ERROR("droplet_sph_node: %s (paused)", lastError_.c_str());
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
            ROS_ERROR("droplet_sph_node: %s", lastError_.c_str());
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
    if (now - lastSnap >= std::chrono::duration<double>(snapPeriodS_.load()) || state == State::Finished) {
      lastSnap = now;
      {
        std::lock_guard<std::mutex> lock(snapMutex_);
        snap_.stepsPerS = stepsPerS;
        snap_.realTimeFactor = rtf;
      }
      takeSnapshot(state, error);
      if (state == State::Finished && exitAtEnd_) {
        std::this_thread::sleep_for(std::chrono::duration<double>(2.0 * snapPeriodS_.load()));  // let it publish
        ROS_INFO("droplet_sph_node: finished at t = %g (exit_at_end)", solver_->time());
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
  for (ros::Publisher* p : {&particlesPub_, &anglePub_, &spreadPub_, &statusPub_, &markersPub_}) p->shutdown();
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
  if (!parentFrame_.empty()) {  // so that rviz's fixed frame (world) has our frame: no TF warning
    staticTf_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
    geometry_msgs::TransformStamped tf;
    tf.header.stamp = ros::Time::now();
    tf.header.frame_id = parentFrame_;
    tf.child_frame_id = frameId_;
    tf.transform.rotation.w = 1.0;
    staticTf_->sendTransform(tf);
  }
  services_.push_back(pnh_.advertiseService("set_contact_angle", &DropletSphNode::onSetContactAngle, this));
  services_.push_back(pnh_.advertiseService("control", &DropletSphNode::onControl, this));
  services_.push_back(pnh_.advertiseService("load_scene", &DropletSphNode::onLoadScene, this));
  services_.push_back(pnh_.advertiseService("save_snapshot", &DropletSphNode::onSaveSnapshot, this));
  services_.push_back(pnh_.advertiseService("load_checkpoint", &DropletSphNode::onLoadCheckpoint, this));
  boost::recursive_mutex::scoped_lock reconfigureLock(reconfigureMutex_);
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<DropletSphConfig>>(reconfigureMutex_, pnh_);
  reconfigure_->updateConfig(inForce_);
  reconfigure_->setCallback([this](DropletSphConfig& c, uint32_t level) { onReconfigure(c, level); });
}

void DropletSphNode::onMasterWatch(const ros::WallTimerEvent&) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getPid", args, result, payload, false) || payload.getType() != XmlRpc::XmlRpcValue::TypeInt) {
    if (!masterLost_) ROS_WARN("droplet_sph_node: the master at %s is gone; the run goes on", ros::master::getURI().c_str());
    masterLost_ = true;
    return;
  }
  const int pid = static_cast<int>(payload);
  if (masterPid_ != 0 && (pid != masterPid_ || masterLost_)) {
    advertiseAll();
    ROS_WARN("droplet_sph_node: a new master (pid %d): topics, services and the reconfigure server registered again", pid);
  }
  masterPid_ = pid, masterLost_ = false;
}

// ------------------------------------------------------------------ publishing

void DropletSphNode::onPublish(const ros::WallTimerEvent&) {
  std::lock_guard<std::mutex> registration(registrationMutex_);
  Snapshot s;
  {
    std::lock_guard<std::mutex> lock(snapMutex_);
    s = snap_;
  }
  std_msgs::Header header;
  header.stamp = ros::Time::now();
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
    Scene askedScene = scene;
    askedScene.wetting = asked;
    for (const std::string& note : {angleRangeNote(asked), capBaseNote(askedScene)}) {
      if (note.empty()) continue;
      res.message += "; note: " + note;
      ROS_WARN("droplet_sph_node: %s", note.c_str());
    }
  }
}

bool DropletSphNode::onControl(Control::Request& req, Control::Response& res) {
  applyControl(req, res);
  if (res.success && (req.command == "pause" || req.command == "start" || req.command == "resume"))
    showInReconfigure([&](DropletSphConfig& c) { c.paused = req.command == "pause"; });
  return true;
}

void DropletSphNode::applyControl(const Control::Request& req, Control::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  res.success = true;
  const std::string& c = req.command;
  if (c == "start" || c == "resume") {
    if (state_ == State::Finished || state_ == State::Failed) {
      res.success = false;
      res.message = std::string("state is ") + stateName(state_) + ": reset or load a scene first";
    } else {
      state_ = State::Running, stepBudget_ = 0;
      res.message = "running";
    }
  } else if (c == "pause") {
    if (state_ == State::Running || state_ == State::Idle) state_ = State::Paused;
    stepBudget_ = 0;
    res.message = std::string("state ") + stateName(state_);
  } else if (c == "step") {
    if (req.steps < 1 || req.steps > 1000000) {
      res.success = false;
      res.message = "steps = " + std::to_string(req.steps) + ": allowed range [1, 1000000]";
    } else if (state_ == State::Finished || state_ == State::Failed) {
      res.success = false;
      res.message = std::string("state is ") + stateName(state_) + ": reset or load a scene first";
    } else {
      state_ = State::Paused, stepBudget_ = req.steps;
      res.message = "stepping " + std::to_string(req.steps) + " steps, then paused";
    }
  } else if (c == "reset") {
    resetRequested_ = true, stepBudget_ = 0;
    if (state_ == State::Finished || state_ == State::Failed) state_ = State::Paused;
    res.message = "reset to t = 0";
  } else {
    res.success = false;
    res.message = "command = '" + c + "': allowed start, pause, resume, step, reset";
  }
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
      ROS_INFO("droplet_sph_node: reconfigure: %s", res.message.c_str());
      inForce_.angle_law = config.angle_law, inForce_.theta_deg = config.theta_deg;
      inForce_.theta_e_deg = config.theta_e_deg, inForce_.theta_a_deg = config.theta_a_deg;
      inForce_.theta_r_deg = config.theta_r_deg;
    } else {
      ROS_WARN("droplet_sph_node: reconfigure refused: %s", res.message.c_str());
    }
  }
  if (level & kRate) {
    publishRate_ = config.publish_rate;  // the server clamps it to the .cfg's [0.1, 1000]
    snapPeriodS_ = 1.0 / publishRate_;
    timer_.setPeriod(ros::WallDuration(1.0 / publishRate_));
    inForce_.publish_rate = publishRate_;
  }
  if (level & kPause) {
    Control::Request req;
    Control::Response res;
    req.command = config.paused ? "pause" : "resume";
    applyControl(req, res);
    if (res.success)
      inForce_.paused = config.paused;
    else
      ROS_WARN("droplet_sph_node: reconfigure refused: %s", res.message.c_str());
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
    ROS_WARN("droplet_sph_node: scene '%s': %s", scene->name.c_str(), note.c_str());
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
    auto scene = std::make_unique<Scene>(req.path.empty() ? loadSceneText(req.yaml) : loadSceneFile(req.path));
    Solver probe(*scene);  // a scene that cannot even start is refused here
    res.message = "loaded scene '" + scene->name + "' (" + std::to_string(probe.particles().nFluid) + " fluid particles)";
    res.message += queueScene(std::move(scene), std::nullopt);  // a fresh start
    res.success = true;
  } catch (const std::exception& e) {
    res.message = e.what();
  }
  return true;
}

bool DropletSphNode::onLoadCheckpoint(LoadCheckpoint::Request& req, LoadCheckpoint::Response& res) {
  res.success = false;
  try {
    Checkpoint c = readCheckpoint(req.path);
    Solver probe(c.scene);
    probe.restore(c.state);  // a state that does not fit its scene is refused here
    res.message = "continuing scene '" + c.scene.name + "' from " + req.path + " at t = " +
                  std::to_string(probe.time()) + ", step " + std::to_string(probe.stepCount());
    res.message += queueScene(std::make_unique<Scene>(std::move(c.scene)), std::move(c.state));
    res.success = true;
  } catch (const std::exception& e) {
    res.message = req.path + ": " + e.what();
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
    H5Output out(req.path, sceneText);
    out.writeFrame(frame);
    res.success = true;
    res.message = "wrote " + req.path + " (t = " + std::to_string(frame.time) + ", " + std::to_string(frame.x.size()) + " particles)";
  } catch (const std::exception& e) {
    res.message = e.what();
  }
  return true;
}

}  // namespace droplet_sph
