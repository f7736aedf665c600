// Checkpoints for bit-identical restarts (HDF5): the scene text and the SolverState.
#pragma once
#include <string>

#include "droplet_sph/core/Scene.hpp"
#include "droplet_sph/core/Solver.hpp"

namespace droplet_sph {

// Writes the solver's state to `path` atomically (a .tmp file renamed over it).
// Throws H5Error.
void writeCheckpoint(const Solver& solver, const std::string& path);

struct Checkpoint {
  Scene scene;        // parsed from the stored text
  SolverState state;
};
// Throws H5Error (unreadable or incomplete file) or SceneError (a bad stored scene).
Checkpoint readCheckpoint(const std::string& path);

}  // namespace droplet_sph
