// The ROS node: a thin shell around one core Solver. The solver runs in its own thread;
// service calls only validate and queue commands, and wall-clock timers publish the latest
// snapshot, /clock and /diagnostics, so none ever waits for a step. No physics here.
// The run's states and what each request does in each: docs/ros_api.md, "Run states".
#pragma once
#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>
#include <std_srvs/Empty.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <atomic>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "droplet_sph/Control.h"
#include "droplet_sph/DropletSphConfig.h"
#include "droplet_sph/LoadCheckpoint.h"
#include "droplet_sph/LoadScene.h"
#include "droplet_sph/SaveSnapshot.h"
#include "droplet_sph/SetContactAngle.h"
#include "droplet_sph/core/Diagnostics.hpp"
#include "droplet_sph/core/H5Output.hpp"
#include "droplet_sph/core/Recorder.hpp"
#include "droplet_sph/core/Scene.hpp"
#include "droplet_sph/core/Solver.hpp"
#include "droplet_sph/ros/RosConversions.hpp"

namespace droplet_sph {

class DropletSphNode {
public:
  // Reads the parameters and loads the scene; throws std::runtime_error with a one-line
  // reason on a bad parameter or scene.
  DropletSphNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  // Ends the run as a stop when it is neither finished nor failed: the last state recorded
  // and summary.json written with status "stopped" (with ~output_dir).
  ~DropletSphNode();

private:
  enum class State { Idle, Running, Paused, Finished, Failed };
  static const char* stateName(State s);

  struct Snapshot {
    Frame frame;
    Diagnostics diag;
    State state = State::Idle;
    double dt = 0.0, stepsPerS = 0.0, realTimeFactor = 0.0, massDrift = 0.0;
    size_t fluid = 0;
    std::string lastError;
    std::string sceneText;
    std::vector<MirrorPlane> mirrors;  // the scene's symmetry planes (~mirror_symmetry)
    double scale = 1.0;                // the domain's larger side, for marker sizes
    std::vector<std::vector<Vec2>> outlines;  // the solid bodies' surfaces (bodyOutlines)
  };
  // What the last publication showed: outside Running the topics go out only when it changes,
  // and once a second.
  struct Shown {
    long step = -1;
    State state = State::Idle;
    double thetaDDeg = NAN;
    std::string error;
    ros::WallTime at;
  };

  void solverLoop();
  // The run's end: the scene's end time or, with time.rest and a record (~output_dir), rest.
  bool reachedEnd() const { return solver_->time() >= scene_.endTime || (recorder_ && recorder_->atRest()); }
  void takeSnapshot(State state, const std::string& error);
  void onPublish(const ros::WallTimerEvent&);
  void onClock(const ros::WallTimerEvent&);
  void onDiagnostics(const ros::WallTimerEvent&);
  // A header stamp: the run's sim time under use_sim_time, wall time otherwise.
  ros::Time stampOf(double simTime) const;
  // Publishers, services, the reconfigure server and the static transform, with the master.
  void advertiseAll();
  // roscpp does not register again with a restarted master: watch its pid, re-advertise.
  void onMasterWatch(const ros::WallTimerEvent&);
  bool onSetContactAngle(SetContactAngle::Request& req, SetContactAngle::Response& res);
  bool onControl(Control::Request& req, Control::Response& res);
  // The checks and effects of the two services above, shared with onReconfigure.
  void applyAngle(const SetContactAngle::Request& req, SetContactAngle::Response& res);
  void applyControl(const Control::Request& req, Control::Response& res);
  // The state machine: a run-control command (start, resume, pause, step, reset) in the
  // state in force. Returns whether it applies; `message` says what it did or why not. mutex_.
  bool transition(const std::string& command, uint32_t steps, std::string& message);
  State startState() const { return autostart_ ? State::Running : State::Idle; }
  // A run-control command as ~control takes it (the state machine, then reconfigure's paused
  // field): the std_srvs services' one path. Returns whether it applied.
  bool control(const std::string& command, uint32_t steps, std::string& message);
  // std_srvs: ~pause, ~unpause, ~reset (Empty; also ~pause_physics, ~unpause_physics,
  // ~reset_simulation, gazebo's names), ~step (Trigger: one step), ~write_checkpoint.
  bool onEmptyControl(const std::string& command, std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool onStepOnce(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool onWriteCheckpoint(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  // dynamic_reconfigure (cfg/DropletSph.cfg): level bits say which fields changed.
  void onReconfigure(DropletSphConfig& config, uint32_t level);
  void showInReconfigure(const std::function<void(DropletSphConfig&)>& change);
  bool onLoadScene(LoadScene::Request& req, LoadScene::Response& res);
  bool onLoadCheckpoint(LoadCheckpoint::Request& req, LoadCheckpoint::Response& res);
  // Both loads: the scene (and, from a checkpoint, its state) for the solver thread to take
  // up, the scene's notes (returned as "; note: ..." and logged), the reconfigure fields.
  std::string queueScene(std::unique_ptr<Scene> scene, std::optional<SolverState> state);
  bool onSaveSnapshot(SaveSnapshot::Request& req, SaveSnapshot::Response& res);
  // A path from a service request (any client on the ROS graph may send one), confined to
  // ~data_root: a relative path is taken inside it, and the path with .. and symlinks resolved
  // must lie inside. A file to write must not exist unless `overwrite`. Throws
  // std::runtime_error with the reason; returns the resolved absolute path.
  std::string confined(const std::string& asked, bool write = false, bool overwrite = false) const;

  // parameters
  std::string frameId_ = "droplet_sph";  // default: <namespace>/droplet_sph
  std::string parentFrame_ = "world";  // a static identity transform parent -> frameId_ ("" none)
  bool mirrorSymmetry_ = true;
  std::string outputDir_;
  std::filesystem::path dataRoot_;  // ~data_root, resolved (default ~output_dir, else the working folder)
  double publishRate_ = 10.0;
  std::atomic<double> snapPeriodS_{0.1};  // 1 / publishRate_, for the solver thread (live with reconfigure)
  size_t maxCloudPoints_ = 250000;  // ~max_cloud_points: the cloud is decimated above it (0: never)
  double checkpointEvery_ = 0.0;  // sim time between checkpoints (0: none)
  Schedule checkpoints_;
  bool autostart_ = true, exitAtEnd_ = false;
  bool publishClock_ = true;
  double clockRate_ = 50.0;  // Hz of wall clock
  int threads_ = 0;          // OpenMP threads of the solver (0: OpenMP's default)
  std::vector<double> origin_{0.0, 0.0, 0.0};  // frameId_ in parentFrame_ (two nodes side by side)

  ros::NodeHandle pnh_;
  std::mutex registrationMutex_;  // the publishers and services below, while re-advertised
  ros::Publisher particlesPub_, anglePub_, spreadPub_, statusPub_, markersPub_, clockPub_, diagnosticsPub_;
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> staticTf_;
  std::vector<ros::ServiceServer> services_;
  ros::WallTimer timer_, masterWatch_, clockTimer_, diagnosticsTimer_;
  Shown shown_;                  // the publish timer's (one callback at a time)
  long publications_ = 0;        // by the publish timer, while running
  long publicationsSeen_ = 0;    // by the diagnostics timer: the count at its last call
  ros::WallTime diagnosedAt_;    // and when
  int masterPid_ = 0;
  bool masterLost_ = false;
  boost::recursive_mutex reconfigureMutex_;
  std::unique_ptr<dynamic_reconfigure::Server<DropletSphConfig>> reconfigure_;
  DropletSphConfig inForce_;  // the reconfigure fields as applied (reconfigureMutex_)

  // Commands from the services, applied by the solver thread between steps (mutex_).
  std::mutex mutex_;
  State state_ = State::Idle;
  long stepBudget_ = 0;                   // "step N": steps still to take before pausing
  bool resetRequested_ = false;
  struct AngleChange {
    WettingProps::AngleLaw law;
    double theta;           // radians: theta_D (static), theta_e (kistler)
    double thetaR, thetaA;  // radians (hysteresis laws)
  };
  std::optional<AngleChange> pendingAngle_;
  std::unique_ptr<Scene> pendingScene_;
  std::optional<SolverState> pendingState_;  // with pendingScene_: a checkpoint to continue
  std::optional<std::promise<std::string>> checkpointRequest_;  // ~write_checkpoint: its path, when written
  std::string lastError_;

  // Owned by the solver thread.
  Scene scene_;
  std::unique_ptr<Solver> solver_;
  std::unique_ptr<Recorder> recorder_;  // output_dir for the first run, output_dir/reset_<k> after k resets
  int resets_ = 0;
  double initialMass_ = 0.0;

  // The latest state, for the publisher and save_snapshot (snapMutex_).
  std::mutex snapMutex_;
  Snapshot snap_;

  std::atomic<double> simTime_{0.0};  // for /clock: the solver's time after its last step
  std::atomic<bool> quit_{false};
  std::thread worker_;
};

}  // namespace droplet_sph
