// Basic types of the droplet_sph core.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace droplet_sph {

using Vec2 = Eigen::Vector2d;

// Phase ids carried by every particle. Fluid particles are liquid or gas; wall
// (dummy) particles are solid.
enum Phase : int32_t { kLiquid = 0, kGas = 1, kSolid = 2 };
constexpr int kNumPhases = 3;
const char* phaseName(int phase);

// Sides of the rectangular domain, in the order used for arrays of four.
enum Side : int { kLeft = 0, kRight = 1, kBottom = 2, kTop = 3 };
const char* sideName(int side);

// What a domain side does to the flow.
enum class BoundaryType { NoSlip, FreeSlip, Symmetry, Periodic };
const char* boundaryTypeName(BoundaryType b);

constexpr double kPi = 3.14159265358979323846;

}  // namespace droplet_sph
