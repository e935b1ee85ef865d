// Engine benchmarks: right-hand-side evaluations per second (the equations of
// motion alone, the baseline every other figure is a ratio to), and the input
// layer's decks read per second.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "engine/input/deck.h"
#include "engine/trajectory/equations_of_motion.h"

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

}  // namespace

BENCHMARK_MAIN();
