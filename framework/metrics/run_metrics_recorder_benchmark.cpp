// Cost of the time-refined metrics on a run shaped like the paper's simulation (section V-C): one
// agent crossing 90 m at 10 m/s through five obstacles in sinusoidal motion, recorded every
// 0.01 s. Reports the obstacle-truth evaluations per recorded step, the refinement's price.
#include <benchmark/benchmark.h>

#include <cmath>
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

}  // namespace
}  // namespace foresight

BENCHMARK_MAIN();
