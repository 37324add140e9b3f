// Cost of the time-refined metrics on a run shaped like the paper's simulation (section V-C): one
// agent crossing 90 m at 10 m/s through five obstacles in sinusoidal motion, recorded every
// 0.01 s. Reports the obstacle-truth evaluations per recorded step, the refinement's price.
// BM_SwarmSwap: N agents swapping through the centre of a 10 m sphere at 2 m/s, no obstacles, the
// agent-pair scan alone: its time per step grows as N log N plus the near pairs (agent_pairs.hpp),
// not as the N^2 / 2 pairs.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "metrics/run_metrics_recorder.hpp"

namespace foresight {
namespace {

class SinusoidWorld final : public GroundTruth {
 public:
  explicit SinusoidWorld(double speed) : speed_(speed) {}
  std::size_t obstacle_count() const override { return 5; }
  ObstacleTruth obstacle(std::size_t index, double t) const override {
    ++evaluations;
    const double x = 15.0 * static_cast<double>(index + 1);
    const double phase = 1.3 * static_cast<double>(index);
    ObstacleTruth truth;
    truth.id = static_cast<ObstacleId>(index);
    truth.position = Vec3(x, 2.0 * std::sin(speed_ / 2.0 * t + phase), 1.0);
    truth.velocity = Vec3(0.0, speed_ * std::cos(speed_ / 2.0 * t + phase), 0.0);
    truth.half_extent = Vec3::Constant(0.15);
    return truth;
  }
  std::optional<std::size_t> index_of(ObstacleId id) const override {
    return static_cast<std::size_t>(id);
  }
  mutable std::size_t evaluations = 0;

 private:
  double speed_;
};

void BM_PaperLikeRun(benchmark::State& state) {
  const double obstacle_speed = static_cast<double>(state.range(0));
  SinusoidWorld world(obstacle_speed);
  TrajectoryPiece piece;
  piece.duration = 10.0;
  piece.position.col(0) = Vec3(0, 0, 1);
  piece.position.col(1) = Vec3(10, 0, 0);
  const std::vector<Trajectory> motions{Trajectory({piece})};
  const double step = 0.01;
  const int steps = 900;
  for (auto _ : state) {
    RunMetricsRecorder recorder({{"agent", 0.15, Vec3(90, 0, 1), 0.15}}, {}, 0.0);
    for (int k = 0; k < steps; ++k)
      recorder.record_interval(k * step, (k + 1) * step, motions, &world);
    benchmark::DoNotOptimize(recorder.finish(steps * step, false, {}, 1));
  }
  state.counters["truth_evals_per_step"] = benchmark::Counter(
      static_cast<double>(world.evaluations) / (static_cast<double>(state.iterations()) * steps));
}
BENCHMARK(BM_PaperLikeRun)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond);

/// Points spread evenly over a sphere (a Fibonacci lattice).
std::vector<Vec3> sphere_points(int count, double radius) {
  std::vector<Vec3> points;
  const double golden_angle = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / count;
    const double ring = std::sqrt(1.0 - z * z);
    points.emplace_back(radius * ring * std::cos(golden_angle * i),
                        radius * ring * std::sin(golden_angle * i), radius * z);
  }
  return points;
}

void BM_SwarmSwap(benchmark::State& state) {
  const auto count = static_cast<int>(state.range(0));
  const double speed = 2.0;
  const double radius = 10.0;
  std::vector<Trajectory> motions;
  std::vector<AgentMetricsSetup> setups;
  for (const Vec3& start : sphere_points(count, radius)) {
    TrajectoryPiece piece;
    piece.duration = 2.0 * radius / speed;
    piece.position.col(0) = start;
    piece.position.col(1) = -start.normalized() * speed;
    motions.emplace_back(std::vector<TrajectoryPiece>{piece});
    setups.push_back({"agent", 0.15, -start, 0.15});
  }
  const double step = 0.01;
  const int steps = 100;
  for (auto _ : state) {
    RunMetricsRecorder recorder(setups, {}, 0.0);
    for (int k = 0; k < steps; ++k)
      recorder.record_interval(k * step, (k + 1) * step, motions, nullptr);
    benchmark::DoNotOptimize(recorder.finish(steps * step, false, {}, 1));
  }
  state.counters["per_step"] =
      benchmark::Counter(static_cast<double>(steps) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SwarmSwap)->Arg(8)->Arg(32)->Arg(128)->Arg(512)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace foresight

BENCHMARK_MAIN();
