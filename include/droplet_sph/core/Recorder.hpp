// Records a run to a folder: run.h5 (+ run.xdmf) at the scene's output intervals and
// summary.json at the end. Used by the CLI runner; knows nothing about terminals.
#pragma once
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "droplet_sph/core/Analysis.hpp"
#include "droplet_sph/core/Diagnostics.hpp"
#include "droplet_sph/core/H5Output.hpp"
#include "droplet_sph/core/Solver.hpp"

namespace droplet_sph {

// The fluid and wall particles of the current state (ghosts left out). With maxPoints > 0 and
// more particles than that, every k-th (k = ceil(n / maxPoints); the fluid is kept sorted by
// cell, so the subset covers the domain evenly): a decimated view for display.
Frame makeFrame(const Solver& solver, size_t maxPoints = 0);

// Times k * interval (k = 0, 1, ...) for periodic output: due(t) is true once t has reached
// the next of them, which then moves past t. A slack of 1e-9 max(1, t) keeps a time hit by
// round-off from being missed. An interval <= 0 is never due.
class Schedule {
public:
  explicit Schedule(double interval = 0.0) : interval_(interval) {}
  bool due(double t);
  // The next time becomes the first one strictly after t (not t itself).
  void skipPast(double t) { next_ = following(t); }

private:
  double following(double t) const;
  double interval_, next_ = 0.0;
};

class Recorder {
public:
  // Creates `outDir` if needed and opens outDir/run.h5. Throws H5Error / std::runtime_error.
  Recorder(const std::string& outDir, const Scene& scene);

  // Writes a timeseries row and/or a frame when the solver's time has reached the next
  // output time. Call after every step (and once before the first).
  void observe(const Solver& solver);
  // Writes a timeseries row and a frame now (the end of a run, or its last state on failure).
  void recordNow(const Solver& solver);
  // Writes summary.json. `status` is "finished" or "failed"; `error` is empty or one line.
  void writeSummary(const Solver& solver, const std::string& status, const std::string& error);

  // With the scene's time.rest: the liquid has been at rest long enough to end the run.
  bool atRest() const { return rest_.atRest(); }
  const Diagnostics& initial() const { return initial_; }
  const std::string& outDir() const { return outDir_; }

private:
  void writeRow(const Diagnostics& d);
  void writeFrame(const Solver& solver);

  std::string outDir_;
  std::unique_ptr<H5Output> h5_;
  Schedule rows_, frames_;
  double lastRowTime_ = -1.0, lastFrameTime_ = -1.0;
  bool writeFrames_;
  bool hasDrop_, surfaceTension_, contactDiagnostics_;
  std::vector<Diagnostics> history_;  // every timeseries row, for the end-of-run metrics
  RestWatch rest_;                    // fed every row (never at rest without time.rest)
  double impactTime_ = NAN;  // first row with a contact line
  double viscousTimeScale_ = NAN, inertialTimeScale_ = NAN;  // 4 mu / (rho D0^2), U / D0
  bool haveInitial_ = false;
  Diagnostics initial_;
  std::chrono::steady_clock::time_point start_;
  double observeSeconds_ = 0.0;  // wall time spent in diagnostics and output
};

}  // namespace droplet_sph
