// droplet_sph_run SCENE.yaml --out DIR [--set key=value ...] [--end-time T] [--threads N]
//                 [--checkpoint-every T]
// droplet_sph_run --restart CHECKPOINT.h5 --out DIR [--end-time T] [--threads N] [--checkpoint-every T]
// Batch runner on the ROS-free core. Exit codes: 0 finished, 2 bad input, 3 blow-up,
// 4 output error, 128 + the signal for a run stopped by SIGINT or SIGTERM (its files written).
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "droplet_sph/core/Analysis.hpp"
#include "droplet_sph/core/Checkpoint.hpp"
#include "droplet_sph/core/Recorder.hpp"
#include "droplet_sph/core/Scene.hpp"
#include "droplet_sph/core/Solver.hpp"
#include "droplet_sph/core/Wetting.hpp"

using namespace droplet_sph;

namespace {

// SIGINT / SIGTERM: the loop ends after the step in progress and the run is written as stopped.
volatile std::sig_atomic_t g_signal = 0;
extern "C" void onSignal(int sig) { g_signal = sig; }

const char* kUsage =
    "usage: droplet_sph_run SCENE.yaml --out DIR [--set key=value ...] [--end-time T] [--threads N]\n"
    "                       [--checkpoint-every T]\n"
    "       droplet_sph_run --restart CHECKPOINT.h5 --out DIR [--end-time T] [--threads N] [--checkpoint-every T]\n"
    "  --set key=value   override any scene key (dotted path, e.g. phases.liquid.mu=0.1)\n"
    "  --end-time T      run to sim time T instead of the scene's time.end\n"
    "  --threads N       OpenMP threads (default: OMP_NUM_THREADS or all cores)\n"
    "  --checkpoint-every T  write DIR/checkpoint.h5 (atomically) every T of sim time\n"
    "  --restart FILE    continue the run saved in a checkpoint, bit-identically (the scene is\n"
    "                    the checkpoint's own; --set is not allowed)\n"
    "writes DIR/run.h5, DIR/run.xdmf, DIR/summary.json\n";

struct Args {
  std::string scene, out, restart;
  Overrides sets;
  double endTime = -1.0, checkpointEvery = 0.0;
  std::string endTimeText;
  int threads = 0;
};

[[noreturn]] void usageError(const std::string& msg) {
  std::cerr << "droplet_sph_run: " << msg << "\n" << kUsage;
  std::exit(2);
}

double positiveNumber(const std::string& flag, const std::string& text) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v) && v > 0) return v;
  } catch (const std::logic_error&) {
  }
  usageError(flag + " " + text + ": must be a positive number");
}

Args parseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usageError(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "-h" || arg == "--help") {
      std::cout << kUsage;
      std::exit(0);
    } else if (arg == "--out") a.out = value();
    else if (arg == "--set") {
      try {
        a.sets.push_back(parseOverride(value()));
      } catch (const SceneError& e) {
        usageError(e.what());
      }
    } else if (arg == "--end-time") {
      a.endTimeText = value();
      a.endTime = positiveNumber(arg, a.endTimeText);
    } else if (arg == "--threads") a.threads = static_cast<int>(positiveNumber(arg, value()));
    else if (arg == "--checkpoint-every") a.checkpointEvery = positiveNumber(arg, value());
    else if (arg == "--restart") a.restart = value();
    else if (!arg.empty() && arg[0] == '-') usageError("unknown option " + arg);
    else if (a.scene.empty()) a.scene = arg;
    else usageError("more than one scene file given: " + arg);
  }
  if (!a.restart.empty()) {
    if (!a.scene.empty()) usageError("--restart takes the scene from the checkpoint: drop " + a.scene);
    if (!a.sets.empty()) usageError("--set cannot change a restarted run's scene");
  } else if (a.scene.empty()) {
    usageError("no scene file given");
  } else if (a.endTime > 0) {
    a.sets.push_back({"time.end", a.endTimeText});  // part of the scene text, so checkpoints keep it
  }
  if (a.out.empty()) usageError("--out DIR is required");
  return a;
}

// Progress on stderr: a redrawn bar on a terminal, a plain line every 10 s otherwise.
class Progress {
public:
  explicit Progress(double endTime) : end_(endTime), tty_(isatty(STDERR_FILENO)), start_(clock::now()) {}
  void update(const Solver& s, bool force = false) {
    const auto now = clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (!force && since < (tty_ ? 0.25 : 10.0)) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double frac = std::min(1.0, s.time() / end_);
    const double stepsPerS = wall > 0 ? s.stepCount() / wall : 0.0;
    const double eta = frac > 0 ? wall * (1 - frac) / frac : 0.0;
    char line[256];
    std::snprintf(line, sizeof line, "t = %.5g / %.5g  step %ld  dt %.3g  %.0f steps/s  ETA %.0f s",
                  s.time(), end_, s.stepCount(), s.dt(), stepsPerS, eta);
    if (tty_) {
      const int width = 30, filled = static_cast<int>(frac * width);
      std::fprintf(stderr, "\r[%s%s] %3.0f%% %s   ", std::string(filled, '#').c_str(),
                   std::string(width - filled, '.').c_str(), 100 * frac, line);
    } else {
      std::fprintf(stderr, "%3.0f%% %s\n", 100 * frac, line);
    }
  }
  void done() {
    if (tty_) std::fprintf(stderr, "\n");
  }

private:
  using clock = std::chrono::steady_clock;
  double end_;
  bool tty_;
  clock::time_point start_, last_{};
};

}  // namespace

int main(int argc, char** argv) {
  const Args args = parseArgs(argc, argv);
  if (args.threads > 0) omp_set_num_threads(args.threads);

  Scene scene;
  std::optional<SolverState> restart;
  try {
    if (args.restart.empty()) {
      scene = loadSceneFile(args.scene, args.sets);
    } else {
      Checkpoint c = readCheckpoint(args.restart);
      scene = std::move(c.scene);
      restart = std::move(c.state);
    }
  } catch (const SceneError& e) {
    std::cerr << "droplet_sph_run: " << e.what() << "\n";
    return 2;
  } catch (const H5Error& e) {
    std::cerr << "droplet_sph_run: " << e.what() << "\n";
    return 2;
  }
  if (args.endTime > 0) scene.endTime = args.endTime;

  std::unique_ptr<Solver> solver;
  std::unique_ptr<Recorder> recorder;
  try {
    solver = std::make_unique<Solver>(scene);
    if (restart) solver->restore(*restart);
    recorder = std::make_unique<Recorder>(args.out, scene);
  } catch (const std::invalid_argument& e) {
    std::cerr << "droplet_sph_run: " << args.restart << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "droplet_sph_run: " << e.what() << "\n";
    return 4;
  }
  if (restart) std::cerr << "droplet_sph_run: restarted from " << args.restart << " at t = " << solver->time()
                         << ", step " << solver->stepCount() << "\n";
  const std::string checkpointPath = args.out + "/checkpoint.h5";
  Schedule checkpoints(args.checkpointEvery);  // interval 0 (no --checkpoint-every): never
  checkpoints.skipPast(solver->time());
  const ParticleSet& ps = solver->particles();
  std::cerr << "droplet_sph_run: scene '" << scene.name << "': " << ps.nFluid << " fluid + " << ps.nWall
            << " wall particles, kernel " << kernelTypeName(scene.kernel) << " h/dx " << scene.hOverDx
            << ", " << omp_get_max_threads() << " threads\n";
  for (const std::string& note : {angleRangeNote(scene.wetting), backgroundNote(scene), kernelNote(scene), capBaseNote(scene)})
    if (!note.empty()) std::cerr << "note: " << note << "\n";

  Progress progress(scene.endTime);
  DtLimit lastLimit = solver->dtLimit();
  std::cerr << "time step " << solver->dt() << ", limited by " << dtLimitName(lastLimit) << "\n";
  if (scene.fixedDt && lastLimit != DtLimit::Fixed)
    std::cerr << "note: the fixed dt " << *scene.fixedDt << " breaks the " << dtLimitName(lastLimit)
              << " limit; using the adaptive step " << solver->dt() << "\n";
  try {
    recorder->observe(*solver);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    while (solver->time() < scene.endTime * (1 - 1e-12) && !recorder->atRest() && !g_signal) {
      solver->step();
      recorder->observe(*solver);
      if (checkpoints.due(solver->time())) writeCheckpoint(*solver, checkpointPath);
      if (solver->dtLimit() != lastLimit) {
        lastLimit = solver->dtLimit();
        if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
        std::cerr << "t = " << solver->time() << ": time step " << solver->dt() << ", now limited by "
                  << dtLimitName(lastLimit) << "\n";
      }
      progress.update(*solver);
    }
    progress.update(*solver, true);
    progress.done();
    recorder->recordNow(*solver);
    recorder->writeSummary(*solver, g_signal ? "stopped" : "finished", "");
  } catch (const BlowUpError& e) {
    progress.done();
    std::cerr << "droplet_sph_run: " << e.what() << "\n";
    try {
      recorder->recordNow(*solver);
      recorder->writeSummary(*solver, "failed", e.what());
    } catch (const std::exception& e2) {
      std::cerr << "droplet_sph_run: also failed to record the last state: " << e2.what() << "\n";
    }
    return 3;
  } catch (const std::exception& e) {
    progress.done();
    std::cerr << "droplet_sph_run: " << e.what() << "\n";
    return 4;
  }
  if (g_signal) {
    std::cerr << "droplet_sph_run: stopped by signal " << g_signal << " at t = " << solver->time() << " (step "
              << solver->stepCount() << "); wrote " << args.out << "/{run.h5, run.xdmf, summary.json}\n";
    return 128 + g_signal;
  }
  if (scene.stopsAtRest())
    std::cerr << "droplet_sph_run: " << (recorder->atRest() ? "at rest" : "not at rest by the end time") << " (time.rest)\n";
  std::cerr << "droplet_sph_run: done: " << solver->stepCount() << " steps to t = " << solver->time()
            << "; wrote " << args.out << "/{run.h5, run.xdmf, summary.json}\n";
  return 0;
}
