// Surface tension as a stress tensor (CSF, Hu & Adams 2006; paper eqs. 9-10).
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "droplet_sph/core/CellGrid.hpp"
#include "droplet_sph/core/Kernels.hpp"
#include "droplet_sph/core/ParticleSet.hpp"

namespace droplet_sph {

// Surface tension coefficient of each colour pair (k, l), symmetric; zero where a pair has
// no tension: alpha[liquid][gas] = alpha_lg, and in the three-phase model alpha_sl, alpha_sg.
using PairCoefficients = std::array<std::array<double, kNumPhases>, kNumPhases>;

// For every particle i in rows [0, nRows) of colour k and every other colour l with
// alpha^kl > 0, the colour gradient toward l (C^kl = 1 on particles of colour l, 0 elsewhere):
//   gradC^kl_i = sigma_i sum_j (C_i/sigma_i^2 + C_j/sigma_j^2) F_ij e_ij   (C_i = 0)
// and the surface stress summed over the pairs (eq. 11), each in the form of eq. 10 with the
// isotropic coefficient c (surfaceStress: 1 Lafaurie's tensor, 1/d Hu & Adams' eq. 9-10):
//   Pi_i = sum_l alpha^kl (c |gradC^kl|^2 I - gradC^kl gradC^kl) / |gradC^kl|.
// ps.gradC gets the gradient toward the other fluid phase (the liquid-gas one). Particles
// with no neighbour of another colour (or a vanishing gradient) get Pi = 0 and hasPi = 0 and
// cost nothing further. Returns the number of rows with Pi != 0.
size_t computeSurfaceStress(const PairList& pairs, const PairCoefficients& alpha, double h, double isotropic,
                            size_t nRows, ParticleSet& ps);

// At a free surface (gas: none) the outside has no particles, so the stress form's outer half
// of the band and the gas's pressure are missing: the liquid's surface layer would have to
// carry a tension (p ~ -alpha |gradC| there) and pairs up (the tensile instability; measured:
// the Laplace drop's surface clumps in pairs and the drop stays square). The free surface
// takes the curvature form instead (CSF, Brackbill et al. 1992, as in Morris 2000), in three
// steps (the last, curvatureForces, also the two-phase curvature form's):
//
// freeSurfaceNormals: the colour gradient toward the empty outside from the support's deficit.
// A full support sums to sum_j F_ij e_ij / sigma_j^2 ~ 0, so the outside's share is minus that
// of the particles present (walls of the gas's colour, eq. 13, count as outside):
//   gradC_i = -sigma_i sum_{j not gas} F_ij e_ij / sigma_j^2,
// for liquid rows whose kernel support is less than fillCut full (fill_i = sum_j W_ij / sigma0;
// deeper in, the sum is the lattice's disorder, not a surface); 0 elsewhere.
void freeSurfaceNormals(const PairList& pairs, double h, size_t nRows, const std::vector<double>& fill,
                        double fillCut, ParticleSet& ps);
// freeSurfaceBand: the integral of |gradC| across a flat surface of the lattice, over the rows
// that carry a gradient (fill < fillCut): 1/2 for the whole support (the liquid's half of the
// band; the outside's half is missing), 0.463 for the quintic at h = dx and a cut of 0.97 (the
// outermost row only), 0.496 at h = 1.3 dx (two rows).
double freeSurfaceBand(const Kernel& kernel, double dx, double sigma0, double fillCut);
// curvatureForces, the continuum surface force of either form's curvature (after any eq. 12
// correction of the normals, and with the ghosts' gradC set): with n the outward normal (from
// the liquid into the gas) of every fluid particle with a colour gradient, of either phase,
// the curvature kappa_i = div n along the surface, the least-squares slope of n . t_i over the
// neighbours with a normal (weights V_j |F_ij| / r_ij, t_i the tangent) - a fit along the band
// needs no correction for its missing support - clamped to |kappa| <= 1 / dx, and the force
// on each particle, volume 1 / sigma_i (Brackbill et al.'s alpha kappa delta, toward the liquid),
//   f_i = -alpha' kappa_i |gradC_i| n_i / sigma_i,
// with alpha' = alpha for two phases, whose band's |gradC| integrates to 1 across a flat
// interface, and alpha / freeSurfaceBand at a free surface, so that its half band carries
// exactly alpha. Returns the number of surface particles.
size_t curvatureForces(const PairList& pairs, double alpha, double dx, size_t nRows, const ParticleSet& ps,
                       std::vector<Vec2>& force);

// Pi from a colour gradient and a unit normal: alpha |gradC| (c I - n n), with c = 1 the
// tensor of Lafaurie et al. (J. Comput. Phys. 113, 1994) and c = 1/d that of Hu & Adams (2006;
// the paper's eq. 9). They differ by an isotropic stress, whose divergence is a gradient the
// pressure takes up: the same force on a closed interface and the same Laplace jump, but with
// c = 1/d the band's normal stress -alpha |gradC| (1 - 1/d) must be matched by a pressure dip.
inline Sym2 surfaceStress(double alpha, double gradCNorm, const Vec2& n, double c) {
  const double s = alpha * gradCNorm;
  return {s * (c - n.x() * n.x()), -s * n.x() * n.y(), s * (c - n.y() * n.y())};
}

}  // namespace droplet_sph
