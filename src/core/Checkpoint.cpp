#include "droplet_sph/core/Checkpoint.hpp"

#include "droplet_sph/core/H5Output.hpp"

namespace droplet_sph {
namespace {

// Layout: /clock = [time, dt, steps, dt limit, velocity field applied]; /fluid/<field>;
// /wetting/clock = [law, theta, theta_e, line speed, theta_a, theta_r]; /wetting/speed_{t,value};
// /wetting/anchors = [wall, x, y, toward-gas x, y, u0, force0] per line (hysteresis laws).
constexpr int kFormat = 2;
constexpr size_t kAnchorValues = 7;

std::vector<double> component(const std::vector<Vec2>& v, int c) {
  std::vector<double> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) out[i] = v[i][c];
  return out;
}

std::vector<Vec2> vectors(const std::vector<double>& x, const std::vector<double>& y, const std::string& what) {
  if (x.size() != y.size()) throw H5Error("checkpoint: " + what + ": x and y differ in length");
  std::vector<Vec2> out(x.size());
  for (size_t i = 0; i < x.size(); ++i) out[i] = Vec2(x[i], y[i]);
  return out;
}

}  // namespace

void writeCheckpoint(const Solver& solver, const std::string& path) {
  const SolverState s = solver.state();
  H5Arrays d;
  d.ints.push_back({"/format", {kFormat}});
  d.doubles.push_back({"/clock", {s.time, s.dt, double(s.steps), double(static_cast<int>(s.dtLimit)),
                                  s.velocityFieldApplied ? 1.0 : 0.0}});
  d.doubles.push_back({"/fluid/rx", component(s.r, 0)});
  d.doubles.push_back({"/fluid/ry", component(s.r, 1)});
  d.doubles.push_back({"/fluid/vx", component(s.v, 0)});
  d.doubles.push_back({"/fluid/vy", component(s.v, 1)});
  d.doubles.push_back({"/fluid/ax", component(s.a, 0)});
  d.doubles.push_back({"/fluid/ay", component(s.a, 1)});
  d.doubles.push_back({"/fluid/m", s.m});
  d.doubles.push_back({"/fluid/sigma", s.sigma});
  d.ints.push_back({"/fluid/phase", s.phase});
  d.ints.push_back({"/fluid/colour", s.colour});
  d.ints.push_back({"/fluid/id", s.id});
  const WettingState& w = s.wetting;
  d.doubles.push_back(
      {"/wetting/clock", {double(static_cast<int>(w.law)), w.theta, w.thetaE, w.lineSpeed, w.thetaA, w.thetaR}});
  std::vector<double> anchors;
  for (const LineAnchor& a : w.anchors)
    anchors.insert(anchors.end(), {double(a.wall), a.point.x(), a.point.y(), a.towardGas.x(), a.towardGas.y(), a.u0, a.force0});
  d.doubles.push_back({"/wetting/anchors", anchors});
  std::vector<double> st, sv;
  for (const auto& sample : w.speedSamples) st.push_back(sample.t), sv.push_back(sample.value);
  d.doubles.push_back({"/wetting/speed_t", st});
  d.doubles.push_back({"/wetting/speed_value", sv});
  h5WriteFileAtomic(path, solver.scene().text, d);
}

Checkpoint readCheckpoint(const std::string& path) {
  // A run.h5 or a snapshot (frames, no /format) is the most likely wrong file: say so.
  if (!h5HasRootLink(path, "format") && h5HasRootLink(path, "frames"))
    throw H5Error(path + " is a snapshot or run record (frames), not a checkpoint: checkpoints are written by "
                  "droplet_sph_run --checkpoint-every, the node's ~checkpoint_every or ~write_checkpoint");
  const std::vector<int32_t> format = h5ReadInts(path, "/format");
  if (format.size() != 1 || format[0] != kFormat)
    throw H5Error("checkpoint " + path + ": unknown format (expected " + std::to_string(kFormat) + ")");
  Checkpoint c{loadSceneText(h5ReadStringAttribute(path, "/", "scene")), {}};
  SolverState& s = c.state;
  const std::vector<double> clock = h5ReadDoubles(path, "/clock");
  if (clock.size() != 5) throw H5Error("checkpoint " + path + ": /clock has " + std::to_string(clock.size()) + " values, expected 5");
  s.time = clock[0], s.dt = clock[1], s.steps = static_cast<long>(clock[2]);
  s.dtLimit = static_cast<DtLimit>(static_cast<int>(clock[3]));
  s.velocityFieldApplied = clock[4] != 0.0;
  s.r = vectors(h5ReadDoubles(path, "/fluid/rx"), h5ReadDoubles(path, "/fluid/ry"), "position");
  s.v = vectors(h5ReadDoubles(path, "/fluid/vx"), h5ReadDoubles(path, "/fluid/vy"), "velocity");
  s.a = vectors(h5ReadDoubles(path, "/fluid/ax"), h5ReadDoubles(path, "/fluid/ay"), "acceleration");
  s.m = h5ReadDoubles(path, "/fluid/m");
  if (c.scene.freeSurface) s.sigma = h5ReadDoubles(path, "/fluid/sigma");  // two phases sum it afresh
  s.phase = h5ReadInts(path, "/fluid/phase");
  s.colour = h5ReadInts(path, "/fluid/colour");
  s.id = h5ReadInts(path, "/fluid/id");
  const std::vector<double> w = h5ReadDoubles(path, "/wetting/clock");
  if (w.size() != 6) throw H5Error("checkpoint " + path + ": /wetting/clock has " + std::to_string(w.size()) + " values, expected 6");
  s.wetting.law = static_cast<WettingProps::AngleLaw>(static_cast<int>(w[0]));
  s.wetting.theta = w[1], s.wetting.thetaE = w[2], s.wetting.lineSpeed = w[3];
  s.wetting.thetaA = w[4], s.wetting.thetaR = w[5];
  const std::vector<double> a = h5ReadDoubles(path, "/wetting/anchors");
  if (a.size() % kAnchorValues != 0)
    throw H5Error("checkpoint " + path + ": /wetting/anchors has " + std::to_string(a.size()) + " values, not a multiple of 7");
  for (size_t k = 0; k < a.size(); k += kAnchorValues)
    s.wetting.anchors.push_back({static_cast<int>(a[k]), Vec2(a[k + 1], a[k + 2]), Vec2(a[k + 3], a[k + 4]), a[k + 5], a[k + 6]});
  const std::vector<double> st = h5ReadDoubles(path, "/wetting/speed_t"), sv = h5ReadDoubles(path, "/wetting/speed_value");
  if (st.size() != sv.size()) throw H5Error("checkpoint " + path + ": speed filter arrays differ in length");
  for (size_t i = 0; i < st.size(); ++i) s.wetting.speedSamples.push_back({st[i], sv[i]});
  return c;
}

}  // namespace droplet_sph
