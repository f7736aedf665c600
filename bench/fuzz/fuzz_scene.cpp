// libFuzzer target for the scene loader (issue 8): every input must either load or be
// refused with a one-line SceneError; any other exception, a crash or a sanitizer report is a
// finding. Accepted scenes small enough to be cheap are also built into a Solver and stepped,
// so a scene the loader lets through cannot crash the solver either (a blow-up is a clean
// BlowUpError; a rejected run-time setting a clean std::invalid_argument).
// Input: optional leading lines "--set key=value" (the CLI's overrides), then the YAML text.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "droplet_sph/core/Scene.hpp"
#include "droplet_sph/core/Solver.hpp"

using namespace droplet_sph;

namespace {
void requireOneLine(const char* kind, const std::string& what) {
  if (what.empty() || what.find('\n') != std::string::npos) {
    std::fprintf(stderr, "%s message is not one line: [%s]\n", kind, what.c_str());
    std::abort();
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  Overrides overrides;
  std::istringstream lines(text);
  std::string line, yaml;
  bool header = true;
  while (std::getline(lines, line)) {
    if (header && line.rfind("--set ", 0) == 0) {
      try {
        overrides.push_back(parseOverride(line.substr(6)));
      } catch (const SceneError& e) {
        requireOneLine("SceneError", e.what());
        return 0;
      }
      continue;
    }
    header = false;
    yaml += line + "\n";
  }
  Scene scene;
  try {
    scene = loadSceneText(yaml, overrides);
  } catch (const SceneError& e) {
    requireOneLine("SceneError", e.what());
    return 0;
  }
  // Solver only for scenes of at most ~2500 lattice sites, and a few steps of them.
  const double sites = (scene.width() / scene.dx + 8) * (scene.height() / scene.dx + 8);
  if (sites > 2500) return 0;
  try {
    Solver solver(scene);
    for (int i = 0; i < 3; ++i) solver.step();
  } catch (const BlowUpError& e) {
    requireOneLine("BlowUpError", e.what());
  } catch (const std::invalid_argument& e) {
    requireOneLine("invalid_argument", e.what());
  }
  return 0;
}
