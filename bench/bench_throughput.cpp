// Throughput of one solver step, in particle-steps per second, for a 2D two-phase box of
// ~20,000 fluid particles with no-slip walls all round (issue 2, item 6), without and with
// surface tension (issue 3). Argument: threads.
//   build/bench_throughput --benchmark_min_time=5
#include <benchmark/benchmark.h>
#include <omp.h>

#include "droplet_sph/core/Solver.hpp"

using namespace droplet_sph;

namespace {

Scene twoPhaseBox(const std::string& kernel, double hOverDx, bool surfaceTension = false) {
  return loadSceneText(std::string(surfaceTension ? "surface_tension: {alpha: 1}\n" : "") + R"(
name: bench_two_phase_box
domain: {xmin: 0, xmax: 1, ymin: 0, ymax: 1}
resolution: {dx: 1/141, kernel: )" + kernel + R"(, h_over_dx: )" + std::to_string(hOverDx) + R"(}
boundaries: {left: no_slip, right: no_slip, bottom: no_slip, top: no_slip}
phases:
  liquid: {rho0: 1, mu: 0.01, c0: 20, background: 100}
  gas: {rho0: 0.1, mu: 0.001, gamma: 1.4, c0: 20, background: 100}
fill: gas
bodies: [{shape: circle, phase: liquid, center: [0.5, 0.5], radius: 0.25}]
gravity: [0, -1]
time: {dt: adaptive, end: 1}
)");
}

void stepBox(benchmark::State& state, const std::string& kernel, double hOverDx, bool st = false) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  Solver solver(twoPhaseBox(kernel, hOverDx, st));
  for (int i = 0; i < 20; ++i) solver.step();  // leave the initial lattice
  for (auto _ : state) solver.step();
  const double n = static_cast<double>(solver.particles().nFluid);
  state.counters["fluid_particles"] = n;
  state.counters["interface_fraction"] = double(solver.interfaceParticles()) / n;
  state.counters["pairs_per_particle"] = double(solver.pairs().pairs()) / (n + solver.particles().nWall);
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(n * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_StepQuintic(benchmark::State& s) { stepBox(s, "quintic", 1.0); }
void BM_StepWendlandC2(benchmark::State& s) { stepBox(s, "wendland_c2", 1.3); }
void BM_StepQuinticSurfaceTension(benchmark::State& s) { stepBox(s, "quintic", 1.0, true); }

}  // namespace

BENCHMARK(BM_StepQuintic)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StepWendlandC2)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StepQuinticSurfaceTension)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
