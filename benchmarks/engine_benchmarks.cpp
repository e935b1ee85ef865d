// Engine benchmarks: right-hand-side evaluations per second (the equations of
// motion alone, the baseline every other figure is a ratio to; then the whole
// vehicle model), the cost of one reference ascent (steps, evaluations, time),
// the input layer's decks read per second and the parameter registry's name
// look-ups. scripts/bench prints the ratios.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/input/deck.h"
#include "engine/input/json_case.h"
#include "engine/model/parameter_registry.h"
#include "engine/synthesis/case_evaluation.h"
#include "engine/synthesis/synthesis.h"
#include "engine/trajectory/equations_of_motion.h"
#include "engine/trajectory/flight.h"
#include "engine/trajectory/gis_flight.h"
#include "tests/engine/trajectory/reference_ascent.h"
#include "tests/support/allocation_counter.h"

namespace {

using sssp::trajectory::AppliedForces;
using sssp::trajectory::MotionConstants;
using sssp::trajectory::State;
namespace state = sssp::trajectory::state;

State AscentState() {
  State y = State::Zero();
  y[state::kRadius] = 20925741.0 + 150000.0;
  y[state::kVelocity] = 7000.0;
  y[state::kFlightPathAngle] = 12.0;
  y[state::kAzimuth] = 90.0;
  y[state::kLatitude] = 28.5;
  y[state::kLongitude] = 280.0;
  y[state::kWeight] = 1.2e6;
  return y;
}

// The baseline: one evaluation of the 12 state equations with gravity J2-J4.
void BM_EquationsOfMotion(benchmark::State& bench) {
  const MotionConstants constants;
  AppliedForces forces;
  forces.thrust_lb = 2.4e6;
  forces.axial_aero_lb = -3e4;
  forces.normal_aero_lb = 1e4;
  forces.alpha_deg = 3.0;
  forces.weight_flow_lb_per_s = 5400.0;
  forces.propulsion_on = true;
  State y = AscentState(), dydt;
  for (auto _ : bench) {
    sssp::trajectory::StateDerivative(constants, 100.0, y, forces, 400.0, &dydt, nullptr);
    benchmark::DoNotOptimize(dydt);
    y[state::kVelocity] += 1e-9;  // keep the input live
  }
  bench.counters["rhs_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EquationsOfMotion);

sssp::model::ParameterSet SingleStageDeck() {
  return sssp::input::ReadDeckFile(std::filesystem::path(SSSP_SOURCE_DIR) / "studies" / "decks" /
                                   "gtsm-single-stage.deck")
      .cases[0]
      .trajectory;
}

// One evaluation of the whole vehicle model (attitude, atmosphere, aerodynamics,
// propulsion, equations of motion) in the mated ascent section.
void BM_VehicleModel(benchmark::State& bench) {
  const auto data1 = SingleStageDeck();
  std::string error;
  const auto inputs = sssp::trajectory::BuildTrajectoryInputs(data1, 0, {}, &error);
  if (!inputs) {
    bench.SkipWithError(error.c_str());
    return;
  }
  sssp::trajectory::GtsmModel model(*inputs);
  State y = AscentState(), dydt;
  y[state::kRadius] = 20925741.0 + 40000.0;
  y[state::kVelocity] = 2000.0;
  y[state::kFlightPathAngle] = 60.0;
  y[state::kWeight] = 60000.0;
  model.BeginSection(3, 30.0, y);
  for (auto _ : bench) {
    model.Derivative(60.0, y, &dydt);
    benchmark::DoNotOptimize(dydt);
    y[state::kVelocity] += 1e-9;
  }
  bench.counters["rhs_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VehicleModel);

// The reference ascent: the shipped single-stage deck flown from the pad to apogee.
void BM_ReferenceAscent(benchmark::State& bench) {
  const auto data1 = SingleStageDeck();
  std::int64_t evaluations = 0, steps = 0;
  for (auto _ : bench) {
    const auto result = sssp::trajectory::FlyTrajectory(data1, 0, {}, nullptr);
    if (!result.succeeded()) {
      bench.SkipWithError(result.message.c_str());
      return;
    }
    evaluations = result.derivative_evaluations;
    steps = result.steps;
    benchmark::DoNotOptimize(result.y_end);
  }
  bench.counters["rhs_evaluations"] = static_cast<double>(evaluations);
  bench.counters["steps"] = static_cast<double>(steps);
  bench.counters["ascents_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReferenceAscent);

// A study worker's case: the trial deck's 100 payload variants (C(103) =
// 20,000 to 29,900 lb, the comparison with the original program) one after
// another through one workspace, as `sssp study run` hands cases to a worker
// thread; evaluation only, no store. Counters a case: RHS evaluations and heap
// allocations (operator new, counted by tests/support/allocation_counter).
void BM_WarmWorkerCase(benchmark::State& bench) {
  const auto cases =
      sssp::input::ReadCasesFile(std::filesystem::path(SSSP_SOURCE_DIR) / "tests" / "data" /
                                     "original" / "trial-25klb" / "trial-25klb.deck",
                                 nullptr);
  sssp::model::CaseInput input = cases.front();
  sssp::synthesis::SynthesisWorkspace workspace;
  // Into one kept result, as a study's worker evaluates into an outcome the
  // writer handed back.
  sssp::synthesis::CaseResult result;
  const auto evaluate = [&](int variant) {
    input.orbiter.Set("C", {103}, 20000.0 + 100.0 * (variant % 100));
    sssp::synthesis::EvaluateCase(input, {}, sssp::synthesis::EvaluationMode::kSynthesis,
                                  &workspace, nullptr, nullptr, &result);
  };
  evaluate(99);  // the workspace warm, as after a worker's first case
  std::int64_t evaluations = 0, allocations = 0, count = 0;
  for (auto _ : bench) {
    const long before = sssp::testing::AllocationCount();
    evaluate(static_cast<int>(count));
    allocations += sssp::testing::AllocationCount() - before;
    evaluations += result.rhs_evaluations;
    ++count;
    if (!result.succeeded()) {
      bench.SkipWithError(result.message.c_str());
      return;
    }
    benchmark::DoNotOptimize(result.metrics);
  }
  const double n = static_cast<double>(std::max<std::int64_t>(count, 1));
  bench.counters["rhs_per_case"] = static_cast<double>(evaluations) / n;
  bench.counters["allocations_per_case"] = static_cast<double>(allocations) / n;
  bench.counters["cases_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WarmWorkerCase)->Unit(benchmark::kMillisecond);

// The reference run's ascent (tests/data/original/trial-25klb) with the
// compiled profile's GIS blocks 1 and 2 from the deck's guesses
// (tests/engine/trajectory/reference_ascent.h).
sssp::model::ParameterSet ReferenceAscentWithBlocks() {
  return sssp::trajectory::ReferenceAscentWithBlocks(std::filesystem::path(SSSP_SOURCE_DIR) /
                                                     "tests" / "data" / "original" / "trial-25klb" /
                                                     "trial-25klb.deck");
}

// One converged ascent (blocks 1 and 2, then the final flight). Arg 1: each
// trajectory of a block restarts from the state saved at its first section
// (the original); 0: from the launch. Counters per block: trajectories flown
// and derivative evaluations to convergence; the total of the whole run.
void BM_ConvergedAscent(benchmark::State& bench) {
  const sssp::model::ParameterSet data1 = ReferenceAscentWithBlocks();
  sssp::trajectory::IterationOptions options;
  options.initial_slope = 20.0;
  options.restart_at_block = bench.range(0) != 0;
  sssp::trajectory::IteratedFlightResult last;
  for (auto _ : bench) {
    last = sssp::trajectory::FlyWithIteration(data1, 1, {}, options, nullptr);
    if (!last.succeeded()) {
      bench.SkipWithError("the ascent did not converge");
      return;
    }
    benchmark::DoNotOptimize(last.flight.y_end);
  }
  std::int64_t total = last.flight.derivative_evaluations;
  for (const auto& block : last.blocks) {
    const std::string m = std::to_string(block.block);
    bench.counters["gis" + m + "_trajectories"] = block.trajectories;
    bench.counters["gis" + m + "_rhs"] = static_cast<double>(block.derivative_evaluations);
    bench.counters["gis" + m + "_rhs_per_trajectory"] =
        static_cast<double>(block.derivative_evaluations) / block.trajectories;
    total += block.derivative_evaluations;
  }
  bench.counters["rhs_total"] = static_cast<double>(total);
  bench.counters["ascents_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ConvergedAscent)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_ReadBaselineDeck(benchmark::State& bench) {
  const std::string text = sssp::input::ReadTextFile(std::filesystem::path(SSSP_SOURCE_DIR) /
                                                     "studies" / "decks" / "baseline-25klb.deck");
  for (auto _ : bench) {
    sssp::input::Deck deck = sssp::input::ReadDeck(text, "baseline.deck");
    benchmark::DoNotOptimize(deck);
  }
  bench.counters["decks_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReadBaselineDeck);

// Every name and alias of the three blocks, as the tables spell them and in
// lower case, then names no block knows: what the readers and the GIS set-up
// ask the registry.
void BM_ParameterLookup(benchmark::State& bench) {
  using sssp::model::Block;
  const sssp::model::ParameterRegistry& registry = sssp::model::ParameterRegistry::Get();
  std::vector<std::pair<Block, std::string>> queries;
  for (Block block : {Block::kData3, Block::kData2, Block::kData1}) {
    for (const sssp::model::ParameterSpec& spec : registry.Parameters(block)) {
      queries.emplace_back(block, std::string(spec.name));
      std::string lower(spec.name);
      for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      queries.emplace_back(block, lower);
      for (std::string_view alias : spec.aliases) queries.emplace_back(block, std::string(alias));
    }
    for (const char* unknown : {"NOSUCH", "XYZZY", "Q9", "LONGERNAME"})
      queries.emplace_back(block, unknown);
  }
  for (auto _ : bench) {
    for (const auto& [block, name] : queries) {
      benchmark::DoNotOptimize(registry.Find(block, name));
    }
  }
  bench.SetItemsProcessed(bench.iterations() * static_cast<std::int64_t>(queries.size()));
}
BENCHMARK(BM_ParameterLookup);

}  // namespace

BENCHMARK_MAIN();
