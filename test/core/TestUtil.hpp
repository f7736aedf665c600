// Helpers shared by the core tests.
#pragma once
#include <string>

#include "droplet_sph/core/Scene.hpp"
#include "droplet_sph/core/Solver.hpp"

namespace droplet_sph::test {

inline void runTo(Solver& s, double t) {
  while (s.time() < t) s.step();
}

inline std::string sourcePath(const std::string& rel) { return std::string(DROPLET_SPH_SOURCE_DIR) + "/" + rel; }

}  // namespace droplet_sph::test
