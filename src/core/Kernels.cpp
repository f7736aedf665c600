#include "droplet_sph/core/Kernels.hpp"

#include <stdexcept>

#include "droplet_sph/core/Types.hpp"

namespace droplet_sph {

double kernelSupportInH(KernelType type) {
  return type == KernelType::QuinticSpline ? 3.0 : 2.0;
}

Kernel::Kernel(KernelType type, double h)
    : type_(type), h_(h), invH_(1.0 / h), support_(kernelSupportInH(type) * h) {
  switch (type) {
    case KernelType::QuinticSpline: norm_ = 7.0 / (478.0 * kPi * h * h); break;
    case KernelType::WendlandC2: norm_ = 7.0 / (4.0 * kPi * h * h); break;
    case KernelType::WendlandC4: norm_ = 9.0 / (4.0 * kPi * h * h); break;
  }
}

KernelType kernelTypeFromName(const std::string& name) {
  if (name == "quintic") return KernelType::QuinticSpline;
  if (name == "wendland_c2") return KernelType::WendlandC2;
  if (name == "wendland_c4") return KernelType::WendlandC4;
  throw std::invalid_argument("unknown kernel '" + name + "'");
}

const char* kernelTypeName(KernelType type) {
  switch (type) {
    case KernelType::QuinticSpline: return "quintic";
    case KernelType::WendlandC2: return "wendland_c2";
    case KernelType::WendlandC4: return "wendland_c4";
  }
  return "?";
}

const char* phaseName(int phase) {
  switch (phase) {
    case kLiquid: return "liquid";
    case kGas: return "gas";
    case kSolid: return "solid";
  }
  return "?";
}

const char* sideName(int side) {
  static const char* names[] = {"left", "right", "bottom", "top"};
  return side >= 0 && side < 4 ? names[side] : "?";
}

const char* boundaryTypeName(BoundaryType b) {
  switch (b) {
    case BoundaryType::NoSlip: return "no_slip";
    case BoundaryType::FreeSlip: return "free_slip";
    case BoundaryType::Symmetry: return "symmetry";
    case BoundaryType::Periodic: return "periodic";
  }
  return "?";
}

}  // namespace droplet_sph
