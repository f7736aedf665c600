// Micro benchmarks (issue 7, item 5) on the reference state: relax60 (corrected
// model) at dx = 0.5/65 after 200 steps. The neighbour search (cell grid, pair-list build,
// the per-step refresh of a kept list), the kernel, and one whole step with the time of each
// of its passes as counters (ms per step). Argument: OpenMP threads. About a minute:
//   devel/lib/droplet_sph/micro_bench --benchmark_min_time=1
#include <benchmark/benchmark.h>
#include <omp.h>

#include <memory>

#include "droplet_sph/core/Solver.hpp"

using namespace droplet_sph;

namespace {


// One solver, stepped past the initial lattice, shared by the benchmarks.
Solver& reference() {
  static std::unique_ptr<Solver> s;
  if (!s) {
    s = std::make_unique<Solver>(loadSceneFile(DROPLET_SPH_SOURCE_DIR "/config/scenes/relax60.yaml"));
    for (int i = 0; i < 200; ++i) s->step();
  }
  return *s;
}

double searchRadius(const Solver& s) { return s.kernel().support() * (1.0 + s.scene().skin); }

void BM_CellGrid(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const Solver& s = reference();
  CellGrid grid;
  for (auto _ : state) grid.build(s.particles().r, Vec2(-0.1, -0.1), Vec2(0.6, 0.6), searchRadius(s));
  state.counters["particles"] = double(s.particles().size());
}

void BM_PairListBuild(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const Solver& s = reference();
  const ParticleSet& ps = s.particles();
  CellGrid grid;
  grid.build(ps.r, Vec2(-0.1, -0.1), Vec2(0.6, 0.6), searchRadius(s));
  PairListBuilder builder;
  PairList pl;
  const size_t rows = ps.nFluid + ps.nWall;
  for (auto _ : state)
    builder.build(ps.r, rows, grid, s.kernel(), searchRadius(s),
                  [&](size_t i, int32_t j) { return i < ps.nFluid || !ps.isWall(j); }, pl, ps.nFluid);
  state.counters["pairs_per_row"] = double(pl.pairs()) / rows;
  state.counters["rows_per_s"] = benchmark::Counter(double(rows) * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_PairListRefresh(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const Solver& s = reference();
  PairList pl = s.pairs();
  for (auto _ : state) pl.refresh(s.particles().r, s.kernel(), s.particles().nFluid);  // the solver's split
  state.counters["pairs_per_s"] = benchmark::Counter(double(pl.pairs()) * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_Kernel(benchmark::State& state) {
  const Kernel k(KernelType::QuinticSpline, 0.5 / 65);
  double r = 0.0, sum = 0.0;
  for (auto _ : state) {
    r += 1e-5;
    if (r > k.support()) r = 1e-5;
    sum += k.W(r) + k.dWdr(r);
    benchmark::DoNotOptimize(sum);
  }
}

// A whole step; counters: ms per step in each pass (Solver::timings), and throughput.
void BM_Step(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  Solver& s = reference();
  const StepTimings before = s.timings();
  long steps = 0;
  for (auto _ : state) {
    s.step();
    ++steps;
  }
  const StepTimings& after = s.timings();
  const double ms = 1e3 / double(steps);
  state.counters["integrate_ms"] = (after.integrate - before.integrate) * ms;
  state.counters["ghosts_ms"] = (after.ghosts - before.ghosts) * ms;
  state.counters["neighbours_ms"] = (after.neighbours - before.neighbours) * ms;
  state.counters["density_ms"] = (after.density - before.density) * ms;
  state.counters["wetting_ms"] = (after.wetting - before.wetting) * ms;
  state.counters["surface_stress_ms"] = (after.surfaceStress - before.surfaceStress) * ms;
  state.counters["walls_ms"] = (after.walls - before.walls) * ms;
  state.counters["forces_ms"] = (after.forces - before.forces) * ms;
  state.counters["time_step_ms"] = (after.dt - before.dt) * ms;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(double(s.particles().nFluid) * steps, benchmark::Counter::kIsRate);
}

// "Model only what a scene needs" (issue 7, item 3): a step of relax60 at 0.5/65 with parts
// of the model switched off, from the same start. Arg 0: what is on.
//   0 corrected wetting + surface tension + gas (relax60 as shipped)
//   1 three_phase wetting instead
//   2 surface tension without wetting (a drop on a neutral wall)
//   3 no surface tension (two phases, walls)
//   4 no surface tension, gravity on
//   5 liquid only: no gas phase, no surface tension (free-surface drop)
void BM_StepModel(benchmark::State& state) {
  omp_set_num_threads(2);
  const int variant = static_cast<int>(state.range(0));
  Overrides o;
  if (variant == 1) o = {{"wetting.model", "three_phase"}, {"wetting.alpha_sl", "0.5"}, {"wetting.alpha_sg", "1"}};
  if (variant == 2) o = {{"wetting", "~"}};
  if (variant >= 3) o = {{"wetting", "~"}, {"surface_tension", "~"}};
  if (variant == 4) o.push_back({"gravity", "[0, -1]"});
  if (variant == 5) {
    o.push_back({"fill", "none"});
    o.push_back({"phases.gas", "~"});
  }
  Solver s(loadSceneFile(DROPLET_SPH_SOURCE_DIR "/config/scenes/relax60.yaml", o));
  for (int i = 0; i < 100; ++i) s.step();
  for (auto _ : state) s.step();
  state.counters["fluid_particles"] = double(s.particles().nFluid);
  state.counters["pairs"] = double(s.pairs().pairs());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(double(s.particles().nFluid) * state.iterations(), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_StepModel)->DenseRange(0, 5)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_CellGrid)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_PairListBuild)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_PairListRefresh)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Kernel);
BENCHMARK(BM_Step)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_MAIN();
