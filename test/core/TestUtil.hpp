// Helpers shared by the core tests.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "droplet_sph/core/Analysis.hpp"
#include "droplet_sph/core/Diagnostics.hpp"

#include "droplet_sph/core/Scene.hpp"
#include "droplet_sph/core/Solver.hpp"

namespace droplet_sph::test {

inline void runTo(Solver& s, double t) {
  while (s.time() < t) s.step();
}

// Runs a scene to its end, recording diagnostics at its output interval, and returns
// the case metrics (as summary.json would hold them) by name; `historyOut` gets the rows.
inline std::map<std::string, double> runCaseMetrics(const Scene& scene, Solver** keep = nullptr,
                                                    std::vector<Diagnostics>* historyOut = nullptr) {
  static thread_local std::unique_ptr<Solver> last;
  last = std::make_unique<Solver>(scene);
  Solver& s = *last;
  std::vector<Diagnostics> history{measure(s)};
  RestWatch rest = restWatch(scene);
  rest.add(history.back());
  double next = scene.outputInterval;
  while (s.time() < scene.endTime * (1 - 1e-12) && !rest.atRest()) {
    s.step();
    if (s.time() >= next * (1 - 1e-9)) {
      history.push_back(measure(s));
      rest.add(history.back());
      next += scene.outputInterval;
    }
  }
  if (keep) *keep = &s;
  std::map<std::string, double> m;
  for (const auto& [k, v] : caseMetrics(scene, history)) m[k] = v;
  if (historyOut) *historyOut = std::move(history);
  return m;
}

inline std::string sourcePath(const std::string& rel) { return std::string(DROPLET_SPH_SOURCE_DIR) + "/" + rel; }

}  // namespace droplet_sph::test
