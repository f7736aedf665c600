#include "droplet_sph/core/Wetting.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

#include "droplet_sph/core/SurfaceTension.hpp"

namespace droplet_sph {

std::vector<Wall> sceneWalls(const Scene& scene) {
  std::vector<Wall> out;
  for (int side = 0; side < 4; ++side) {
    if (!scene.isWall(side)) continue;
    const bool vertical = side == kLeft || side == kRight;
    const double at = scene.sideCoordinate(side);
    const Vec2 origin = vertical ? Vec2(at, 0) : Vec2(0, at), tangent = vertical ? Vec2(0, 1) : Vec2(1, 0);
    const Vec2 normal = side == kLeft ? Vec2(1, 0) : side == kRight ? Vec2(-1, 0) : side == kBottom ? Vec2(0, 1) : Vec2(0, -1);
    out.push_back({SurfacePiece::halfPlane(origin, normal, tangent), side});
  }
  for (size_t k = 0; k < scene.solids.size(); ++k) out.push_back({scene.solids[k].surface, -1, static_cast<int>(k)});
  return out;
}

int nearestWall(const std::vector<Wall>& walls, const Vec2& p) {
  int k = -1;
  for (size_t w = 0; w < walls.size(); ++w)
    if (k < 0 || walls[w].height(p) < walls[k].height(p)) k = static_cast<int>(w);
  return k;
}

int deepestWall(const std::vector<Wall>& walls, const Vec2& p) {
  const int k = nearestWall(walls, p);
  return k >= 0 && walls[k].height(p) < 0.0 ? k : -1;
}

std::vector<ContactLine> findContactLines(const ParticleSet& ps, const Scene& scene,
                                          const std::vector<Wall>& walls, std::vector<FirstLayer>* layers) {
  const double dx = scene.dx, band = kernelSupportInH(scene.kernel) * scene.h();
  auto nearDomain = [&](const Vec2& p) {
    return p.x() > scene.xmin - band && p.x() < scene.xmax + band && p.y() > scene.ymin - band &&
           p.y() < scene.ymax + band;
  };
  if (layers) layers->assign(walls.size(), FirstLayer{});
  struct Entry {
    double s;
    int phase;
    bool surface = false;  // gas: none - the particle has a free-surface normal (gradC != 0)
    double h = 0.0;        // height above the wall
  };
  // The walls are independent: one per thread, the lines gathered in wall order after.
  std::vector<std::vector<ContactLine>> perWall(walls.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (size_t k = 0; k < walls.size(); ++k) {
    const Wall& w = walls[k];
    std::vector<ContactLine>& lines = perWall[k];
    std::vector<Entry> layer;
    auto consider = [&](size_t i) {
      if (!w.surface.near(ps.r[i], dx)) return;  // a solid's bounding box: cheaper than its distance
      const double h = w.height(ps.r[i]);
      if (h > -0.5 * dx && h < dx) layer.push_back({w.s(ps.r[i]), ps.phase[i], ps.gradC[i].squaredNorm() > 0.0, h});
    };
    for (size_t i = 0; i < ps.nFluid; ++i) consider(i);
    for (size_t i = ps.ghostBegin(); i < ps.size(); ++i)
      if (nearDomain(ps.r[i])) consider(i);
    if (layer.empty()) continue;
    auto bySite = [](const Entry& a, const Entry& b) { return a.s < b.s; };
    std::sort(layer.begin(), layer.end(), bySite);
    const double gap = 2.0 * dx;
    // A free surface (gas: none) has no gas particles to meet: a run of liquid that ends with
    // no neighbour within the gap, at a particle of the free surface (one with a normal: a
    // particle risen a little above the layer leaves a gap in the base, not an end), meets the
    // outside one dx on, at an empty site of the layer - not one behind a wall (a run along the
    // floor ends at the side wall, not at a line).
    if (scene.freeSurface) {
      const size_t m = layer.size();
      const double length = w.surface.isHalfPlane() ? 0.0 : w.surface.length();
      auto empty = [&](double s) {
        const SurfacePoint q = w.closest(w.at(s));
        const Vec2 site = q.point + 0.5 * dx * q.normal;
        return std::none_of(walls.begin(), walls.end(), [&](const Wall& o) { return o.height(site) < 0.0; });
      };
      for (size_t i = 0; i < m; ++i) {
        if (layer[i].phase != kLiquid || !layer[i].surface) continue;
        const bool first = i == 0, last = i + 1 == m;
        const double before = first ? (length > 0 ? layer[i].s - (layer[m - 1].s - length) : HUGE_VAL) : layer[i].s - layer[i - 1].s;
        const double after = last ? (length > 0 ? layer[0].s + length - layer[i].s : HUGE_VAL) : layer[i + 1].s - layer[i].s;
        for (const double sv : {before > gap ? layer[i].s - dx : NAN, after > gap ? layer[i].s + dx : NAN}) {
          if (std::isnan(sv)) continue;
          const double wrapped = length > 0 ? sv - length * std::floor(sv / length) : sv;
          if (empty(wrapped)) layer.push_back({wrapped, kGas, false, layer[i].h});
        }
      }
      std::sort(layer.begin(), layer.end(), bySite);
    }
    // A closed surface: the layer goes on across s = 0 (its first entry again, one length on).
    const size_t n = layer.size();
    if (!w.surface.isHalfPlane()) layer.push_back({layer[0].s + w.surface.length(), layer[0].phase, layer[0].surface, layer[0].h});
    // A single particle of the other phase between two of one phase is noise.
    for (size_t i = 1; i + 1 < layer.size(); ++i)
      if (layer[i - 1].phase == layer[i + 1].phase && layer[i].phase != layer[i - 1].phase &&
          layer[i].s - layer[i - 1].s < gap && layer[i + 1].s - layer[i].s < gap)
        layer[i].phase = layer[i - 1].phase;
    // A run of liquid shorter than a kernel support, parted from a longer run of liquid by a
    // gas gap shorter than a support, is a fragment of that run (a particle or two left on the
    // wall by a film or shed by a fast line), not a drop: it has no contact lines of its own. Its
    // lines would each take Young's whole force against a share of the traction (closure
    // line_force) and kick the few particles around them.
    std::vector<std::pair<size_t, size_t>> runs;  // [first, last + 1) of each run of one phase
    for (size_t i = 0; i < layer.size(); ++i)
      if (i == 0 || layer[i].phase != layer[i - 1].phase || layer[i].s - layer[i - 1].s > gap) runs.push_back({i, i + 1});
      else runs.back().second = i + 1;
    auto phaseOf = [&](size_t r) { return layer[runs[r].first].phase; };
    auto length = [&](size_t r) { return layer[runs[r].second - 1].s - layer[runs[r].first].s + dx; };
    auto touching = [&](size_t r) { return layer[runs[r + 1].first].s - layer[runs[r].second - 1].s <= gap; };  // r, r + 1
    auto fragmentBeside = [&](size_t r, size_t gasRun, size_t other) {  // other: the liquid beyond gasRun
      return phaseOf(gasRun) == kGas && length(gasRun) < band && phaseOf(other) == kLiquid && length(other) > length(r) &&
             touching(std::min(r, gasRun)) && touching(std::min(gasRun, other));
    };
    // Judged on the phases as found, then applied, so that both sides of a drop read alike. On
    // a closed surface the first and last runs are one run cut at s = 0: left alone.
    const bool open = w.surface.isHalfPlane();
    std::vector<size_t> fragments;
    for (size_t r = open ? 0 : 1; r < (open ? runs.size() : runs.size() - 1); ++r)
      if (phaseOf(r) == kLiquid && length(r) < band &&
          ((r >= 2 && fragmentBeside(r, r - 1, r - 2)) || (r + 2 < runs.size() && fragmentBeside(r, r + 1, r + 2))))
        fragments.push_back(r);
    for (const size_t r : fragments)
      for (size_t i = runs[r].first; i < runs[r].second; ++i) layer[i].phase = kGas;
    size_t liquid = 0;
    for (size_t i = 0; i < layer.size(); ++i) {
      liquid += i < n && layer[i].phase == kLiquid;
      if (i == 0) continue;
      const Entry &a = layer[i - 1], &b = layer[i];
      if (a.phase == b.phase || b.s - a.s > gap) continue;
      ContactLine cl;
      cl.wall = static_cast<int>(k);
      cl.s = 0.5 * (a.s + b.s);
      if (cl.s >= w.surface.length()) cl.s -= w.surface.length();  // closed: back into [0, length)
      const SurfacePoint q = w.closest(w.at(cl.s));
      cl.point = q.point;
      cl.layerHeight = 0.5 * (a.h + b.h);
      cl.wallNormal = q.normal, cl.wallTangent = q.tangent;
      cl.towardGas = a.phase == kLiquid ? q.tangent : Vec2(-q.tangent);
      lines.push_back(cl);
    }
    if (layers) (*layers)[k] = {liquid, n};
  }
  std::vector<ContactLine> lines;
  for (const auto& l : perWall) lines.insert(lines.end(), l.begin(), l.end());
  return lines;
}

int wettedWall(const std::vector<FirstLayer>& layers) {
  int best = -1;
  for (size_t k = 0; k < layers.size(); ++k)
    if (layers[k].liquid > 0 && (best < 0 || layers[k].liquid > layers[best].liquid)) best = static_cast<int>(k);
  return best;
}

bool baseExtent(const Scene& scene, const std::vector<Wall>& walls, int k,
                const std::vector<ContactLine>& lines, double& sMin, double& sMax) {
  const Wall& w = walls[k];
  if (!w.surface.isHalfPlane()) {
    // A closed surface: from a line with the liquid toward +s to the next line around the
    // loop with the gas toward +s (sMax may pass the length).
    std::vector<const ContactLine*> on;
    for (const ContactLine& cl : lines)
      if (cl.wall == k) on.push_back(&cl);
    std::sort(on.begin(), on.end(), [](const ContactLine* a, const ContactLine* b) { return a->s < b->s; });
    double best = -1.0;
    for (size_t i = 0; i < on.size(); ++i) {
      if (on[i]->gasTowardPlusS()) continue;
      for (size_t m = 1; m <= on.size(); ++m) {
        const ContactLine* c = on[(i + m) % on.size()];
        if (!c->gasTowardPlusS()) continue;
        const double hi = c->s > on[i]->s ? c->s : c->s + w.surface.length();
        if (hi - on[i]->s > best) best = hi - on[i]->s, sMin = on[i]->s, sMax = hi;
        break;
      }
    }
    return best > 0.0;
  }
  // Ends of the wall along s: a liquid segment open toward one of them reaches it, or,
  // at a symmetry plane, continues in its mirror image.
  const bool alongX = w.side == kBottom || w.side == kTop;
  const int lowSide = alongX ? kLeft : kBottom, highSide = alongX ? kRight : kTop;
  const double lowEnd = scene.sideCoordinate(lowSide), highEnd = scene.sideCoordinate(highSide);
  // Lines inside the domain only: a ghost image's line alone (its source not detected as a
  // line, e.g. at first contact) would open a segment toward the far end.
  std::vector<const ContactLine*> on;
  for (const ContactLine& cl : lines)
    if (cl.wall == k && cl.s >= lowEnd && cl.s <= highEnd) on.push_back(&cl);
  if (on.empty()) return false;
  std::sort(on.begin(), on.end(), [](const ContactLine* a, const ContactLine* b) { return a->s < b->s; });
  // Liquid segments between consecutive lines: a line with the gas toward +s closes one.
  double best = -1.0;
  auto consider = [&](double lo, double hi) {
    if (hi - lo > best) best = hi - lo, sMin = lo, sMax = hi;
  };
  const bool gasUp = on.front()->gasTowardPlusS();
  size_t i = 0;
  if (gasUp) {  // liquid below the first line: open toward the low end
    const double hi = on[0]->s;
    consider(scene.boundary[lowSide] == BoundaryType::Symmetry ? 2 * lowEnd - hi : lowEnd, hi);
    i = 1;
  }
  for (; i < on.size(); ++i) {
    if (on[i]->gasTowardPlusS()) continue;  // a stray closing line
    const double lo = on[i]->s;
    size_t j = i + 1;
    while (j < on.size() && !on[j]->gasTowardPlusS()) ++j;
    if (j < on.size()) {
      consider(lo, on[j]->s);
    } else {  // open toward the high end
      consider(lo, scene.boundary[highSide] == BoundaryType::Symmetry ? 2 * highEnd - lo : highEnd);
    }
    i = j;
  }
  return best > 0.0;
}

std::string angleRangeNote(const WettingProps& w) {
  if (w.model != WettingProps::Model::Corrected) return "";
  char buf[480];
  if (w.closure == WettingProps::Closure::LineForce) {
    const double lo = kReachedLineForceMinDeg, hi = kReachedLineForceMaxDeg;
    std::vector<std::pair<const char*, double>> asked;
    if (w.hysteresis()) asked = {{"theta_r", w.thetaRDeg}, {"theta_a", w.thetaADeg}};
    else asked = {{w.law == WettingProps::AngleLaw::Kistler ? "theta_e" : "theta_D",
                   w.law == WettingProps::AngleLaw::Kistler ? w.thetaEDeg : w.thetaDeg}};
    for (const auto& [name, theta] : asked) {
      if (theta >= lo && theta <= hi) continue;
      std::snprintf(buf, sizeof buf,
                    "%s = %g degrees is outside [%g, %g], the range the line-force closure reaches within 3 "
                    "degrees; %s; see bench/RESULTS.md, contact-angle range",
                    name, theta, lo, hi,
                    theta < lo ? "expect the drop to creep and stop short of it (10 reaches ~20, 20 ~25 at 0.5/45)"
                               : "expect it to stop short of it or to leave the wall (165 reaches ~162; 170 lifts off)");
      return buf;
    }
    return "";
  }
  const bool kistler = w.law == WettingProps::AngleLaw::Kistler;
  const double theta = kistler ? w.thetaEDeg : w.thetaDeg;
  const double lo = w.bandScaling ? kReachedThetaMinBandScaledDeg : kReachedThetaMinDeg;
  if (theta >= lo && theta <= kReachedThetaMaxDeg) return "";
  const char* expect = theta > kReachedThetaMaxDeg
                           ? (w.bandScaling ? "expect the drop to overshoot it (150 reaches ~157) or to leave the wall (165 and more)"
                                            : "expect the drop to stall near 120-135 degrees")
                           : (w.bandScaling ? "expect the drop to stop short of it (15 reaches ~24)"
                                            : "expect the drop to stall near 40-45 degrees; wetting.band_scaling reaches 30");
  // The range was measured with these settings at their defaults.
  const bool measured = w.normalCorrection && w.gradCCorrection && w.wallStress == WettingProps::WallStress::Mirror &&
                        w.contactLayers == 2 && w.contactWidth == 1.0;
  std::snprintf(buf, sizeof buf,
                "%s = %g degrees is outside [%g, %g], the range the corrected model%s reaches within 3 "
                "degrees%s; %s; see bench/RESULTS.md, contact-angle range",
                kistler ? "theta_e" : "theta_D", theta, lo, kReachedThetaMaxDeg,
                w.bandScaling ? " with band scaling" : "",
                measured ? "" : " (measured with the default corrections, wall_stress and contact zone)", expect);
  return buf;
}

Wetting::Wetting(const Scene& scene)
    : scene_(scene),
      walls_(sceneWalls(scene)),
      law_(scene.wetting.law),
      theta_(scene.wetting.thetaDeg * kPi / 180.0),
      thetaE_(scene.wetting.law == WettingProps::AngleLaw::Kistler ? scene.wetting.thetaEDeg * kPi / 180.0 : NAN),
      thetaA_(scene.wetting.thetaADeg * kPi / 180.0),
      thetaR_(scene.wetting.thetaRDeg * kPi / 180.0),
      thetaAdv_(NAN),
      thetaRec_(NAN),
      speed_(scene.wetting.speedWindow > 0 ? scene.wetting.speedWindow : 0.02 * scene.endTime),
      lineSpeed_(NAN) {}

void Wetting::setHysteresis(double thetaR, double thetaA, bool kistler) {
  law_ = kistler ? WettingProps::AngleLaw::KistlerHysteresis : WettingProps::AngleLaw::Hysteresis;
  thetaR_ = thetaR, thetaA_ = thetaA, thetaE_ = NAN;
}

void Wetting::updateWindow() {
  if (law_ == WettingProps::AngleLaw::Hysteresis) {
    thetaAdv_ = thetaA_, thetaRec_ = thetaR_;
  } else if (law_ == WettingProps::AngleLaw::KistlerHysteresis) {
    // Eq. 16 on the advancing end; its mirror on the receding one (the gas advances over
    // the wall with the supplement angle): theta_rec = pi - f_H(|Ca| + f_H^-1(pi - theta_r)).
    const double ca = std::isfinite(lineSpeed_) ? lineCapillaryNumber() : 0.0;
    thetaAdv_ = kistlerAngle(ca, thetaA_);
    thetaRec_ = kPi - kistlerAngle(-ca, kPi - thetaR_);
  } else {
    thetaAdv_ = thetaRec_ = NAN;
  }
}

double Wetting::lineCapillaryNumber() const {
  return scene_.phases[kLiquid].mu * lineSpeed_ / scene_.surfaceTension.alpha;
}

namespace {
// The distance from a to b along wall w (around the loop on a closed surface).
double alongWall(const Wall& w, double a, double b) {
  const double d = std::abs(a - b);
  return w.surface.isHalfPlane() ? d : std::min(d, w.surface.length() - d);
}

// The contact line on wall k nearest to s along the wall, or nullptr.
const ContactLine* nearestLine(const std::vector<ContactLine>& lines, const std::vector<Wall>& walls, int k, double s) {
  const ContactLine* best = nullptr;
  for (const ContactLine& cl : lines)
    if (cl.wall == k && (!best || alongWall(walls[k], cl.s, s) < alongWall(walls[k], best->s, s))) best = &cl;
  return best;
}

// On a closed surface with lines: whether the fluid at s is liquid, from the last line at or
// before s around the loop (liquid after a line with the gas toward -s).
bool liquidAt(const std::vector<ContactLine>& lines, int k, double s) {
  const ContactLine *before = nullptr, *last = nullptr;
  for (const ContactLine& cl : lines) {
    if (cl.wall != k) continue;
    if (cl.s <= s && (!before || cl.s > before->s)) before = &cl;
    if (!last || cl.s > last->s) last = &cl;
  }
  const ContactLine* l = before ? before : last;
  return l && !l->gasTowardPlusS();
}
}  // namespace

void Wetting::update(ParticleSet& ps, double time) {
  const WettingProps& wp = scene_.wetting;
  lines_ = findContactLines(ps, scene_, walls_, &layers_);
  // Contact-line speed from the base half-width of the wetted wall; the filter restarts
  // whenever the drop leaves the walls (or has not touched yet).
  const int wet = wettedWall(layers_);
  double sMin = 0, sMax = 0;
  if (wet >= 0 && baseExtent(scene_, walls_, wet, lines_, sMin, sMax)) {
    speed_.add(time, 0.5 * (sMax - sMin));
    lineSpeed_ = speed_.slope();
  } else {
    speed_.reset();
    lineSpeed_ = NAN;
  }
  if (law_ == WettingProps::AngleLaw::Kistler) theta_ = kistlerAngle(lineCapillaryNumber(), thetaE_);
  updateWindow();
  // Each line's theta_D: the law's, or under hysteresis the static friction of lineThetas().
  lineTheta_.assign(lines_.size(), theta_);
  // A body's own wettability (static law): the angle of its surface at each line.
  for (size_t l = 0; l < lines_.size(); ++l)
    if (const int b = walls_[lines_[l].wall].solid; b >= 0 && scene_.solids[b].ownWettability())
      lineTheta_[l] = scene_.solids[b].thetaAtDeg(lines_[l].s, theta_ * 180.0 / kPi) * kPi / 180.0;
  if (std::isfinite(thetaAdv_)) {
    const double alpha = scene_.surfaceTension.alpha, k = wp.pinningStiffness * alpha / scene_.dx;
    std::vector<LineAnchor> next;
    double sum = 0.0;
    for (size_t l = 0; l < lines_.size(); ++l) {
      const ContactLine& cl = lines_[l];
      // The window of the surface under the line: a body's own pair, else the scene's.
      const int b = walls_[cl.wall].solid;
      const bool own = b >= 0 && scene_.solids[b].ownHysteresis();
      const double fAdv = alpha * std::cos(own ? scene_.solids[b].thetaADeg * kPi / 180.0 : thetaAdv_);
      const double fRec = alpha * std::cos(own ? scene_.solids[b].thetaRDeg * kPi / 180.0 : thetaRec_);
      const double u = cl.point.dot(cl.towardGas);
      // Its anchor: that of the nearest line of the same wall and orientation within 2 dx last
      // step, else a new one here at the middle of the window.
      LineAnchor a{cl.wall, cl.point, cl.towardGas, u, 0.5 * (fAdv + fRec)};
      double best = 2.0 * scene_.dx;
      for (const LineAnchor& m : anchors_)
        if (m.wall == cl.wall && m.towardGas.dot(cl.towardGas) > 0 && (m.point - cl.point).norm() < best)
          best = (m.point - cl.point).norm(), a.u0 = m.u0, a.force0 = m.force0;
      a.point = cl.point;
      const double held = a.force0 - k * (u - a.u0);
      const double force = std::clamp(held, fAdv, fRec);
      if (force != held) a.u0 = u, a.force0 = force;  // slipping: the anchor moves with the line
      lineTheta_[l] = std::acos(std::clamp(force / alpha, -1.0, 1.0));
      next.push_back(a);
      sum += lineTheta_[l];
    }
    anchors_ = std::move(next);
    if (!lines_.empty()) theta_ = sum / lines_.size();
  }
  if (wp.model != WettingProps::Model::Corrected || !wp.gradCCorrection) return;
  // Eq. 13 as a half-plane test: a wall particle is liquid if it lies on the liquid side of
  // the extended profile through the nearest triple point of its wall; with no triple point
  // on that wall it takes the wall's first-layer majority (gas when the drop does not touch).
  // In a solid the straight extension holds within a kernel support of the line: farther off
  // (other faces, the far side of a cylinder) a wall particle takes the phase over its own
  // surface point, from the lines around the loop.
  const double reach2 = std::pow(kernelSupportInH(scene_.kernel) * scene_.h(), 2);
  // The walls do not move: each wall particle's wall and surface coordinate, once.
  if (wallOf_.size() != ps.nWall) {
    wallOf_.resize(ps.nWall), wallS_.resize(ps.nWall);
    for (size_t k = 0; k < ps.nWall; ++k) {
      const Vec2& r = ps.r[ps.wallBegin() + k];
      wallOf_[k] = deepestWall(walls_, r);
      wallS_[k] = wallOf_[k] >= 0 ? walls_[wallOf_[k]].s(r) : 0.0;
    }
  }
#pragma omp parallel for schedule(static)
  for (size_t i = ps.wallBegin(); i < ps.ghostBegin(); ++i) {
    const int k = wallOf_[i - ps.wallBegin()];
    if (k < 0) continue;
    const double s = wallS_[i - ps.wallBegin()];
    const ContactLine* cl = nearestLine(lines_, walls_, k, s);
    if (!cl) {
      ps.colour[i] = layers_[k].majority();
      continue;
    }
    if (walls_[k].side < 0 && (ps.r[i] - cl->point).squaredNorm() > reach2) {
      ps.colour[i] = liquidAt(lines_, k, s) ? kLiquid : kGas;
      continue;
    }
    const Vec2 n = cl->normal(lineTheta_[cl - lines_.data()]);
    ps.colour[i] = (ps.r[i] - cl->point).dot(n) < 0.0 ? kLiquid : kGas;
  }
}

void Wetting::correctNormals(ParticleSet& ps) {
  const WettingProps& wp = scene_.wetting;
  if (wp.model != WettingProps::Model::Corrected || wp.closure != WettingProps::Closure::Eq12 ||
      !wp.normalCorrection || lines_.empty())
    return;
  const double dx = scene_.dx, alpha = scene_.surfaceTension.alpha;
  const double tiny = 1e-6 / (scene_.hOverDx * dx);
  const bool curvature = scene_.surfaceTension.form == SurfaceTensionProps::Form::Curvature;
  // The zone of eq. 12: fluid particles with a normal, in the first contact_layers above a
  // wall and within contact_width of that wall's nearest contact line.
  zoneLine_.assign(ps.nFluid, -1);
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < ps.nFluid; ++i) {
    if (ps.gradC[i].norm() < tiny) continue;
    for (size_t k = 0; k < walls_.size(); ++k) {
      if (walls_[k].height(ps.r[i]) >= wp.contactLayers * dx) continue;
      const double s = walls_[k].s(ps.r[i]);
      const ContactLine* cl = nearestLine(lines_, walls_, static_cast<int>(k), s);
      if (!cl || alongWall(walls_[k], s, cl->s) > wp.contactWidth * dx) continue;
      zoneLine_[i] = static_cast<int32_t>(cl - lines_.data());  // its wall: lines_[..].wall
      break;
    }
  }
  // Band scaling: per line, sin(theta_act) from its liquid particles' own normals.
  std::vector<double> scale(lines_.size(), 1.0);
  if (wp.bandScaling) {
    std::vector<double> sumSin(lines_.size(), 0.0), sumG(lines_.size(), 0.0);
    for (size_t i = 0; i < ps.nFluid; ++i) {
      const int32_t l = zoneLine_[i];
      if (l < 0 || ps.phase[i] != kLiquid) continue;
      sumSin[l] += std::abs(ps.gradC[i].dot(lines_[l].wallTangent));
      sumG[l] += ps.gradC[i].norm();
    }
    // Clamped: a line of one or two particles can give any value for a step.
    const double sinD = std::max(std::sin(theta_), 1e-3);
    for (size_t l = 0; l < lines_.size(); ++l)
      if (sumG[l] > 0.0) scale[l] = std::clamp(sumSin[l] / sumG[l] / sinD, 0.2, 5.0);
  }
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < ps.nFluid; ++i) {
    const int32_t l = zoneLine_[i];
    if (l < 0) continue;
    const Vec2 n = lines_[l].normal(lineTheta_[l]);
    if (curvature) {  // the CSF force takes the corrected normal from gradC (curvatureForces)
      ps.gradC[i] = scale[l] * ps.gradC[i].norm() * (ps.phase[i] == kLiquid ? n : Vec2(-n));
      continue;
    }
    ps.Pi[i] = surfaceStress(alpha * scale[l], ps.gradC[i].norm(), ps.phase[i] == kLiquid ? n : Vec2(-n),
                             scene_.surfaceTension.isotropic());
    ps.hasPi[i] = 1;
  }
}

void Wetting::applyLineForces(ParticleSet& ps, const Kernel& kernel, const std::vector<Vec2>& wallTangential,
                              const std::vector<Vec2>& wallShear) {
  const WettingProps& wp = scene_.wetting;
  wallReaction_ = Vec2::Zero();
  lineWallShear_.clear();
  if (wp.model != WettingProps::Model::Corrected || wp.closure != WettingProps::Closure::LineForce) return;
  const size_t nl = lines_.size();
  const double support2 = kernel.support() * kernel.support(), alpha = scene_.surfaceTension.alpha;
  // Per line Young's force, the interface's traction on the wall there (S_l) and the walls'
  // shear on the fluid (the wall-parallel viscous force of the wall pairs), each summed over
  // the fluid particles whose nearest wall carries a line, at that particle's nearest line.
  std::vector<Vec2> young(nl), traction(nl, Vec2::Zero());
  for (size_t l = 0; l < nl; ++l) young[l] = alpha * std::cos(lineTheta_[l]) * lines_[l].towardGas;
  lineWallShear_.assign(nl, 0.0);
  Vec2 total = Vec2::Zero();
  for (size_t i = 0; i < ps.nFluid; ++i) {
    const Vec2 &t = wallTangential[i], &shear = wallShear[i];
    const bool hasT = t.x() != 0.0 || t.y() != 0.0;
    if (!hasT && shear.x() == 0.0 && shear.y() == 0.0) continue;
    const int k = nearestWall(walls_, ps.r[i]);  // a wall exists: i has wall neighbours
    const ContactLine* cl = nearestLine(lines_, walls_, k, walls_[k].s(ps.r[i]));
    if (cl) lineWallShear_[cl - lines_.data()] += shear.dot(cl->towardGas);
    if (!hasT) continue;
    total += t;
    if (cl) {
      traction[cl - lines_.data()] += t;
    } else {
      ps.a[i] -= t / ps.m[i];
      total -= t;
    }
  }
  // Each line within `reach` kernel supports of particle i, with W(|r_i - x_l| / reach).
  auto nearLines = [&](size_t i, double reach, auto&& f) {
    for (size_t l = 0; l < nl; ++l) {
      const double d2 = (ps.r[i] - lines_[l].point).squaredNorm();
      if (d2 < support2 * reach * reach) f(l, kernel.W(std::sqrt(d2) / reach));
    }
  };
  // The particles that take the line forces (wetting.line_force_on): the fluid, or the liquid
  // only, within line_force_reach supports.
  const bool liquidOnly = wp.lineForceOn == WettingProps::LineForceOn::Liquid;
  const double reach = wp.lineForceReach;
  auto spread = [&](size_t i, auto&& f) {
    if (!liquidOnly || ps.phase[i] == kLiquid) nearLines(i, reach, f);
  };
  // Per line the normalisations sum_j m_j W_j and sum_j V_j W_j (V_j = m_j / rho0 of j's
  // phase) and, in the curvature form, the liquid's normals sum_j W_j gradC_j; ghosts included.
  auto volume = [&](size_t i) { return ps.m[i] / scene_.phases[ps.phase[i]].rho0; };
  std::vector<double> massW(nl, 0.0), volumeW(nl, 0.0);
  std::vector<Vec2> normalW(nl, Vec2::Zero());
  std::vector<std::array<double, 5>> fitW(nl, {0, 0, 0, 0, 0});
  const bool curvature = scene_.surfaceTension.form == SurfaceTensionProps::Form::Curvature;
  auto visit = [&](size_t i) {
    spread(i, [&](size_t l, double W) {
      massW[l] += ps.m[i] * W;
      volumeW[l] += volume(i) * W;
    });
    if (curvature && ps.phase[i] == kLiquid)
      nearLines(i, 1.0, [&](size_t l, double W) {
        normalW[l] += W * ps.gradC[i];
        const double g = ps.gradC[i].norm();
        if (g > 0.0) {
          const Vec2 n = ps.gradC[i] / g;
          const double th = std::atan2(n.dot(lines_[l].towardGas), n.dot(lines_[l].wallNormal));
          const double d = (ps.r[i] - lines_[l].point).norm(), w = W * g;
          auto& a = fitW[l];
          a[0] += w, a[1] += w * d, a[2] += w * d * d, a[3] += w * th, a[4] += w * d * th;
        }
      });
  };
  for (size_t i = 0; i < ps.nFluid; ++i) visit(i);
  for (size_t i = ps.ghostBegin(); i < ps.size(); ++i) visit(i);
  // The curvature form (at a free surface always) has no stress pairs with the walls and
  // leaves out the interface's own pull at its end, alpha t along the interface; its part along
  // the wall, -alpha cos(theta_act) t_gas, goes in beside Young's force (the contact-line force
  // of Huber et al. 2016): alpha (cos theta_l - cos theta_act) t_gas. theta_act is the angle of
  // the liquid's normals within a kernel support of x_l (n = n_wall cos theta + t_gas sin theta)
  // extrapolated to the line: the intercept of the least-squares line theta_i = theta_act + k d_i,
  // d_i = |r_i - x_l|, weights W(d_i) |gradC_i| (the normals up a curved interface turn with it,
  // so their mean is not the line's angle); their mean where the fit is singular.
  if (curvature)
    for (size_t l = 0; l < nl; ++l) {
      const Vec2& n = normalW[l];
      const auto& a = fitW[l];
      const double det = a[0] * a[2] - a[1] * a[1];
      const double cosAct = det > 1e-12 * a[0] * a[2]   ? std::cos((a[2] * a[3] - a[1] * a[4]) / det)
                            : n.squaredNorm() > 0.0 ? n.normalized().dot(lines_[l].wallNormal)
                                                    : std::cos(lineTheta_[l]);
      young[l] = alpha * (std::cos(lineTheta_[l]) - cosAct) * lines_[l].towardGas;
    }
  // Young's force as an acceleration, the traction as a force density: both depend only on
  // the distance to the line's point.
  std::vector<Vec2> accel(nl, Vec2::Zero()), tractionPerVolume(nl, Vec2::Zero());
  for (size_t l = 0; l < nl; ++l) {
    if (massW[l] > 0.0) accel[l] = young[l] / massW[l];
    if (volumeW[l] > 0.0) tractionPerVolume[l] = traction[l] / volumeW[l];
  }
  for (size_t i = 0; i < ps.nFluid; ++i) {
    Vec2 f = Vec2::Zero();
    spread(i, [&](size_t l, double W) { f += W * (ps.m[i] * accel[l] - volume(i) * tractionPerVolume[l]); });
    ps.a[i] += f / ps.m[i];
    total += f;
  }
  wallReaction_ = -total;
}

}  // namespace droplet_sph
