#include "droplet_sph/core/Recorder.hpp"

#include "droplet_sph/core/Analysis.hpp"

#include <sys/resource.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace droplet_sph {
namespace {

std::string jsonString(const std::string& s) {
  std::ostringstream o;
  o << '"';
  for (char c : s) {
    switch (c) {
      case '"': o << "\\\""; break;
      case '\\': o << "\\\\"; break;
      case '\n': o << "\\n"; break;
      case '\t': o << "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) o << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
        else o << c;
    }
  }
  o << '"';
  return o.str();
}

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream o;
  o << std::setprecision(10) << v;
  return o.str();
}

}  // namespace

Recorder::Recorder(const std::string& outDir, const Scene& scene)
    : outDir_(outDir),
      rows_(scene.outputInterval),
      frames_(scene.frameInterval),
      writeFrames_(scene.writeFrames),
      hasDrop_(scene.drop() != nullptr),
      surfaceTension_(scene.surfaceTension.on),
      contactDiagnostics_(scene.drop() && !sceneWalls(scene).empty() && (scene.phases[kGas].present || scene.freeSurface)),
      rest_(restWatch(scene)),
      start_(std::chrono::steady_clock::now()) {
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec) throw std::runtime_error("cannot create output folder '" + outDir + "': " + ec.message());
  if (const Body* drop = scene.drop()) {
    const PhaseProps& liquid = scene.phases[kLiquid];
    const double D0 = 2 * drop->radius, U = drop->velocity.norm();
    viscousTimeScale_ = 4 * liquid.mu / (liquid.rho0 * D0 * D0);
    inertialTimeScale_ = U > 0 ? U / D0 : NAN;
  }
  h5_ = std::make_unique<H5Output>(outDir + "/run.h5", scene.text);
}

double Schedule::following(double t) const {
  return (std::floor((t + 1e-9 * std::max(1.0, t)) / interval_) + 1) * interval_;
}

bool Schedule::due(double t) {
  if (!(interval_ > 0.0) || t + 1e-9 * std::max(1.0, t) < next_) return false;
  next_ = following(t);
  return true;
}

void Recorder::observe(const Solver& solver) {
  const auto begin = std::chrono::steady_clock::now();
  const double t = solver.time();
  if (rows_.due(t)) writeRow(measure(solver));
  if (writeFrames_ && frames_.due(t)) writeFrame(solver);
  observeSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

void Recorder::recordNow(const Solver& solver) {
  if (solver.time() != lastRowTime_) writeRow(measure(solver));
  if (writeFrames_ && solver.time() != lastFrameTime_) writeFrame(solver);
}

void Recorder::writeRow(const Diagnostics& d) {
  if (!haveInitial_) {
    initial_ = d;
    haveInitial_ = true;
  }
  lastRowTime_ = d.time;
  history_.push_back(d);
  rest_.add(d);
  std::vector<std::pair<std::string, double>> row{{"time", d.time},
                         {"step", double(d.step)},
                         {"dt", d.dt},
                         {"kinetic_energy", d.kineticEnergyLiquid},
                         {"kinetic_energy_gas", d.kineticEnergyGas},
                         {"mass_liquid", d.massLiquid},
                         {"mass_gas", d.massGas},
                         {"momentum_x", d.momentum.x()},
                         {"momentum_y", d.momentum.y()},
                         {"max_density_dev", d.maxDensityDev},
                         {"max_speed", d.maxSpeed},
                         {"wall_penetrations", double(d.wallPenetrations)},
                         {"wall_penetration_depth", d.wallPenetrationDepth},
                         {"wall_reflections", double(d.wallReflections)},
                         {"detached_liquid", double(d.detachedLiquid)}};
  if (hasDrop_) {
    row.insert(row.end(), {{"liquid_com_x", d.liquidCentreOfMass.x()},
                           {"liquid_com_y", d.liquidCentreOfMass.y()},
                           {"semi_axis_x", d.semiAxisX},
                           {"deformation", d.deformation},
                           {"pressure_jump", d.pressureJump},
                           {"liquid_area", d.liquidAreaNow}});
  }
  if (contactDiagnostics_) {
    if (std::isnan(impactTime_) && std::isfinite(d.spreadFactor)) impactTime_ = d.time;
    row.insert(row.end(), {{"contact_angle_fit_deg", d.contactAngleFitDeg},
                           {"contact_angle_local_deg", d.contactAngleLocalDeg},
                           {"contact_angle_left_deg", d.contactAngleLeftDeg},
                           {"contact_angle_right_deg", d.contactAngleRightDeg},
                           {"theta_d_deg", d.thetaDDeg},
                           {"theta_a_deg", d.thetaAdvancingDeg},
                           {"theta_r_deg", d.thetaRecedingDeg},
                           {"line_force_on_walls_x", d.lineForceOnWalls.x()},
                           {"line_force_on_walls_y", d.lineForceOnWalls.y()},
                           {"line_wall_shear", d.lineWallShear},
                           {"spread_factor", d.spreadFactor},
                           {"spread_radius", d.spreadRadius},
                           {"drop_height", d.dropHeight},
                           {"contact_lines", double(d.contactLines)},
                           {"contact_line_speed", d.contactLineSpeed},
                           {"contact_line_ca", d.contactLineCapillaryNumber},
                           // Time since the first contact, as the impact literature plots it:
                           // 4 mu t / (rho D0^2) and t U / D0 (NaN before contact / for U = 0).
                           {"time_viscous", viscousTimeScale_ * (d.time - impactTime_)},
                           {"time_inertial", inertialTimeScale_ * (d.time - impactTime_)},
                           {"normal_deviation_deg", d.maxNormalDeviationDeg}});
    for (int b = 0; b < kWallShearBins; ++b) {
      char name[32];
      std::snprintf(name, sizeof name, "wall_shear_%02d", b);
      row.push_back({name, d.wallShear.empty() ? NAN : d.wallShear[b]});
    }
  }
  if (surfaceTension_) {
    row.insert(row.end(), {{"capillary_number", d.capillaryNumber},
                           {"capillary_number_liquid", d.capillaryNumberLiquid},
                           {"interface_particles", double(d.interfaceParticles)}});
  }
  h5_->appendTimeseries(row);
}

Frame makeFrame(const Solver& solver, size_t maxPoints) {
  const ParticleSet& ps = solver.particles();
  const size_t all = ps.nFluid + ps.nWall;  // ghosts are images, not data
  const size_t stride = maxPoints > 0 && all > maxPoints ? (all + maxPoints - 1) / maxPoints : 1;
  const size_t n = (all + stride - 1) / stride;
  Frame f;
  f.time = solver.time();
  f.x.resize(n), f.y.resize(n), f.vx.resize(n), f.vy.resize(n), f.p.resize(n), f.rho.resize(n);
  f.phase.resize(n), f.id.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const size_t i = k * stride;
    const bool wall = ps.isWall(i);
    f.x[k] = ps.r[i].x();
    f.y[k] = ps.r[i].y();
    f.vx[k] = wall ? 0.0 : ps.v[i].x();  // walls are fixed; their v is only a viscous image
    f.vy[k] = wall ? 0.0 : ps.v[i].y();
    f.p[k] = ps.p[i];
    f.rho[k] = ps.rho[i];
    f.phase[k] = ps.phase[i];
    f.id[k] = ps.id[i];
  }
  return f;
}

void Recorder::writeFrame(const Solver& solver) {
  const Frame f = makeFrame(solver);
  h5_->writeFrame(f);
  lastFrameTime_ = f.time;
}

void Recorder::writeSummary(const Solver& solver, const std::string& status, const std::string& error) {
  const Diagnostics d = measure(solver);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double mass0 = initial_.massLiquid + initial_.massGas;
  const double massDrift = mass0 > 0 ? (d.massLiquid + d.massGas - mass0) / mass0 : 0.0;
  const ParticleSet& ps = solver.particles();
  std::ostringstream j;
  j << "{\n";
  j << "  \"scene\": " << jsonString(solver.scene().name) << ",\n";
  j << "  \"status\": " << jsonString(status) << ",\n";
  j << "  \"error\": " << (error.empty() ? "null" : jsonString(error)) << ",\n";
  j << "  \"particles\": " << ps.nFluid << ",\n";
  j << "  \"wall_particles\": " << ps.nWall << ",\n";
  j << "  \"steps\": " << solver.stepCount() << ",\n";
  j << "  \"sim_time\": " << jsonNumber(solver.time()) << ",\n";
  j << "  \"wall_time_s\": " << jsonNumber(wall) << ",\n";
  j << "  \"particle_steps_per_s\": "
    << jsonNumber(wall > 0 ? double(ps.nFluid) * solver.stepCount() / wall : 0.0) << ",\n";
  // Where the wall time went (solver phases as Solver::timings() splits them; neighbours
  // includes the periodic re-sort), and the peak memory of the process.
  const StepTimings& tm = solver.timings();
  j << "  \"time_split_s\": {\"integrate\": " << jsonNumber(tm.integrate) << ", \"ghosts\": " << jsonNumber(tm.ghosts)
    << ", \"neighbours\": " << jsonNumber(tm.neighbours) << ", \"density_pressure\": " << jsonNumber(tm.density)
    << ", \"wetting\": " << jsonNumber(tm.wetting) << ", \"surface_stress\": " << jsonNumber(tm.surfaceStress) << ", \"walls\": " << jsonNumber(tm.walls)
    << ", \"forces\": " << jsonNumber(tm.forces) << ", \"time_step\": " << jsonNumber(tm.dt)
    << ", \"diagnostics_output\": " << jsonNumber(observeSeconds_) << "},\n";
  j << "  \"pair_list_builds\": " << solver.pairListBuilds() << ",\n";
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  j << "  \"peak_rss_mib\": " << jsonNumber(usage.ru_maxrss / 1024.0) << ",\n";
  j << "  \"last_dt\": " << jsonNumber(solver.dt()) << ",\n";
  j << "  \"dt_limit\": " << jsonString(dtLimitName(solver.dtLimit())) << ",\n";
  for (const auto& [name, value] : caseMetrics(solver.scene(), history_))
    j << "  " << jsonString(name) << ": " << jsonNumber(value) << ",\n";
  j << "  \"final\": {\n";
  // Contact-angle and spread diagnostics (method.md 4): null when no drop touches a wall.
  j << "    \"contact_angle_fit_deg\": " << jsonNumber(d.contactAngleFitDeg) << ",\n";
  j << "    \"contact_angle_local_deg\": " << jsonNumber(d.contactAngleLocalDeg) << ",\n";
  j << "    \"spread_factor\": " << jsonNumber(d.spreadFactor) << ",\n";
  j << "    \"drop_height\": " << jsonNumber(d.dropHeight) << ",\n";
  j << "    \"fit_radius\": " << jsonNumber(d.fitRadius) << ",\n";
  j << "    \"normal_deviation_deg\": " << jsonNumber(d.maxNormalDeviationDeg) << ",\n";
  j << "    \"pressure_jump\": " << jsonNumber(d.pressureJump) << ",\n";
  j << "    \"kinetic_energy\": " << jsonNumber(d.kineticEnergyLiquid) << ",\n";
  j << "    \"kinetic_energy_gas\": " << jsonNumber(d.kineticEnergyGas) << ",\n";
  j << "    \"mass_drift_rel\": " << jsonNumber(massDrift) << ",\n";
  j << "    \"max_density_dev\": " << jsonNumber(d.maxDensityDev) << ",\n";
  j << "    \"max_speed\": " << jsonNumber(d.maxSpeed) << ",\n";
  j << "    \"wall_penetrations\": " << d.wallPenetrations << ",\n";
  j << "    \"wall_reflections\": " << d.wallReflections << ",\n";
  j << "    \"detached_liquid\": " << d.detachedLiquid << "\n";
  j << "  }\n}\n";
  const std::string path = outDir_ + "/summary.json", tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.str();
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace droplet_sph
