#include "bench/bench_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "bench/bench_error.hpp"
#include "bench/statistics.hpp"

namespace foresight {
namespace {

BenchRun locate(const BenchAxes& axes, const RunRecord& record) {
  return locate_run(axes, record.algorithm, record.motion, record.speed, record.noise, record.seed,
                    record.sweep);
}

/// Running sums of the cell metrics.
struct Accumulator {
  int runs = 0, completed = 0, successes = 0, crashed = 0, overran = 0, errors = 0;
  double separation = 0.0;
  int separation_runs = 0;
  double collision_time = 0.0, navigation = 0.0, velocity = 0.0;
  int reached = 0, collisions = 0, failures = 0, agent_collision_free = 0;
  int obstacle_collisions = 0, agent_collisions = 0, bounds_exits = 0;
  int with_obstacle_collision = 0, with_agent_collision = 0, with_bounds_exit = 0;
  int not_arrived = 0;
  std::map<double, CoverageAt> coverage;  ///< sums of the runs' shares, keyed by look-ahead

  void add(const RunRecord& record) {
    ++runs;
    if (record.status == RunStatus::crashed) ++crashed;
    if (record.status == RunStatus::overran) ++overran;
    if (record.status == RunStatus::error) ++errors;
    if (record.status != RunStatus::completed) return;
    const RunOutcome& o = record.outcome;
    ++completed;
    successes += o.success ? 1 : 0;
    if (std::isfinite(o.min_obstacle_separation)) {
      separation += o.min_obstacle_separation;
      ++separation_runs;
    }
    collision_time += o.time_in_collision;
    if (!std::isnan(o.navigation_duration)) {
      navigation += o.navigation_duration;
      velocity += o.mean_velocity;
      ++reached;
    }
    collisions += o.obstacle_collisions + o.agent_collisions;
    failures += o.replan_failures;
    agent_collision_free += o.agent_collisions == 0 ? 1 : 0;
    obstacle_collisions += o.obstacle_collisions;
    agent_collisions += o.agent_collisions;
    bounds_exits += o.bounds_exits;
    with_obstacle_collision += o.obstacle_collisions > 0 ? 1 : 0;
    with_agent_collision += o.agent_collisions > 0 ? 1 : 0;
    with_bounds_exit += o.bounds_exits > 0 ? 1 : 0;
    not_arrived += o.reached_goal ? 0 : 1;
    add_coverage(o);
  }
  void add_coverage(const RunOutcome& o) {
    for (std::size_t k = 0; k < o.forecast_lookahead.size(); ++k) {
      if (k >= o.forecast_coverage_1sigma.size() || k >= o.forecast_coverage_2sigma.size() ||
          std::isnan(o.forecast_coverage_1sigma[k]) || std::isnan(o.forecast_coverage_2sigma[k]))
        continue;
      CoverageAt& at = coverage[o.forecast_lookahead[k]];
      at.one_sigma += o.forecast_coverage_1sigma[k];
      at.two_sigma += o.forecast_coverage_2sigma[k];
      ++at.runs;
    }
  }
  std::vector<CoverageAt> coverage_means() const {
    std::vector<CoverageAt> means;
    for (const auto& [lookahead, sums] : coverage)
      means.push_back(
          {lookahead, sums.one_sigma / sums.runs, sums.two_sigma / sums.runs, sums.runs});
    return means;
  }
  double navigation_mean() const { return mean_or_nan(navigation, reached); }
};

CellSummary cell_summary(const BenchAxes& axes, const BenchRun& key, const Accumulator& sums) {
  CellSummary cell;
  cell.motion = axes.motions[key.motion];
  cell.noise = axes.noises[key.noise];
  cell.algorithm = axes.algorithms[key.algorithm];
  cell.speed = axes.speeds[key.speed];
  cell.sweep = axes.sweep_points[key.sweep];
  cell.runs = sums.runs;
  cell.completed = sums.completed;
  cell.successes = sums.successes;
  cell.crashed = sums.crashed;
  cell.overran = sums.overran;
  cell.errors = sums.errors;
  cell.success_rate = mean_or_nan(sums.successes, sums.runs);
  cell.success_interval = wilson_interval(static_cast<std::uint64_t>(sums.successes),
                                          static_cast<std::uint64_t>(sums.runs));
  cell.min_obstacle_separation = mean_or_nan(sums.separation, sums.separation_runs);
  cell.time_in_collision = mean_or_nan(sums.collision_time, sums.completed);
  cell.navigation_duration = sums.navigation_mean();
  cell.mean_velocity = mean_or_nan(sums.velocity, sums.reached);
  cell.collisions_per_10_runs = mean_or_nan(10.0 * sums.collisions, sums.completed);
  cell.replan_failures = mean_or_nan(sums.failures, sums.completed);
  cell.agent_collision_free_rate = mean_or_nan(sums.agent_collision_free, sums.completed);
  cell.obstacle_collisions_per_10_runs =
      mean_or_nan(10.0 * sums.obstacle_collisions, sums.completed);
  cell.agent_collisions_per_10_runs = mean_or_nan(10.0 * sums.agent_collisions, sums.completed);
  cell.bounds_exits_per_10_runs = mean_or_nan(10.0 * sums.bounds_exits, sums.completed);
  cell.runs_with_obstacle_collision = sums.with_obstacle_collision;
  cell.runs_with_agent_collision = sums.with_agent_collision;
  cell.runs_with_bounds_exit = sums.with_bounds_exit;
  cell.runs_not_arrived = sums.not_arrived;
  return cell;
}

bool succeeded(const RunRecord& record) {
  return record.status == RunStatus::completed && record.outcome.success;
}

/// Compares A and B over the given seeds' record pairs.
PairComparison compare(const std::string& a, const std::string& b, std::string scope,
                       const std::vector<std::pair<const RunRecord*, const RunRecord*>>& paired) {
  PairComparison comparison{a, b, std::move(scope)};
  Accumulator a_sums, b_sums;
  for (const auto& [ra, rb] : paired) {
    const bool sa = succeeded(*ra), sb = succeeded(*rb);
    comparison.a_successes += sa;
    comparison.b_successes += sb;
    comparison.only_a += sa && !sb;
    comparison.only_b += sb && !sa;
    a_sums.add(*ra);
    b_sums.add(*rb);
  }
  comparison.paired_seeds = static_cast<int>(paired.size());
  comparison.difference =
      mean_or_nan(comparison.a_successes - comparison.b_successes, comparison.paired_seeds);
  comparison.p_value = mcnemar_exact_p(static_cast<std::uint64_t>(comparison.only_a),
                                       static_cast<std::uint64_t>(comparison.only_b));
  comparison.navigation_change = a_sums.navigation_mean() / b_sums.navigation_mean() - 1.0;
  return comparison;
}

std::string percent(double rate, int decimals = 0) {
  return std::isnan(rate) ? "-" : fmt::format("{:.{}f}", 100.0 * rate, decimals);
}
std::string fixed(double value, int decimals = 2) {
  if (std::isnan(value)) return "-";
  if (std::isinf(value)) return "inf";
  return fmt::format("{:.{}f}", value, decimals);
}
std::string speed_label(double speed) {
  return std::isnan(speed) ? "configured" : fmt::format("{} m/s", speed);
}
std::string signed_percent(double value) {
  return std::isnan(value) ? "-" : fmt::format("{:+.1f}%", 100.0 * value);
}

std::string seed_list(const std::vector<std::uint64_t>& seeds) {
  std::string text;
  for (std::uint64_t seed : seeds) text += (text.empty() ? "" : ", ") + std::to_string(seed);
  return text;
}

/// One warning per group of two or more seeds of one (sweep point, motion, noise, speed) whose
/// completed runs had the same input digest.
std::vector<std::string> fake_replicates(const BenchAxes& axes,
                                         const std::vector<RunRecord>& records) {
  using Scene = std::tuple<std::size_t, std::size_t, std::size_t, std::size_t, std::string>;
  std::map<Scene, std::vector<std::uint64_t>> seeds_of;
  for (const RunRecord& record : records) {
    if (record.status != RunStatus::completed || record.input_digest.empty()) continue;
    const BenchRun key = locate(axes, record);
    std::vector<std::uint64_t>& seeds =
        seeds_of[{key.sweep, key.motion, key.noise, key.speed, record.input_digest}];
    if (std::find(seeds.begin(), seeds.end(), record.seed) == seeds.end())
      seeds.push_back(record.seed);
  }
  std::vector<std::string> warnings;
  for (auto& [scene, seeds] : seeds_of) {
    if (seeds.size() < 2) continue;
    std::sort(seeds.begin(), seeds.end());
    const auto& [sweep, motion, noise, speed, digest] = scene;
    const std::string point = sweep_label(axes.sweep_keys, axes.sweep_points[sweep]);
    warnings.push_back(fmt::format(
        "{} / {} / {}{}: seeds {} were given the same world and the same sensing (input digest "
        "{}): they are one sample, not {}. Draw what should vary per seed (a layout, drawn "
        "parameters, sensing noise).",
        axes.motions[motion], axes.noises[noise], speed_label(axes.speeds[speed]),
        point.empty() ? "" : " / " + point, seed_list(seeds), digest, seeds.size()));
  }
  return warnings;
}

}  // namespace

BenchSummary summarise_bench(const BenchAxes& axes, const std::vector<RunRecord>& records) {
  BenchSummary summary;
  summary.axes = axes;
  summary.expected_runs = axes.run_count();
  summary.recorded_runs = records.size();
  using CellIndex = std::tuple<std::size_t, std::size_t, std::size_t, std::size_t,
                               std::size_t>;  // sweep, motion, noise, algorithm, speed
  std::map<CellIndex, Accumulator> cells;
  std::map<
      std::tuple<std::size_t, std::size_t, std::size_t, std::size_t, std::uint64_t, std::size_t>,
      const RunRecord*>
      by_seed;
  std::map<std::size_t, Accumulator> per_algorithm;
  for (const RunRecord& record : records) {
    const BenchRun key = locate(axes, record);
    if (!by_seed
             .emplace(std::make_tuple(key.sweep, key.motion, key.noise, key.speed, key.seed,
                                      key.algorithm),
                      &record)
             .second)
      throw BenchError(fmt::format("run {} is recorded twice", describe_run(axes, key)));
    cells[{key.sweep, key.motion, key.noise, key.algorithm, key.speed}].add(record);
    per_algorithm[key.algorithm].add(record);
    if (record.status != RunStatus::completed) summary.unfinished.push_back(record);
  }
  for (std::size_t p = 0; p < axes.sweep_points.size(); ++p)
    for (std::size_t m = 0; m < axes.motions.size(); ++m)
      for (std::size_t n = 0; n < axes.noises.size(); ++n)
        for (std::size_t a = 0; a < axes.algorithms.size(); ++a)
          for (std::size_t s = 0; s < axes.speeds.size(); ++s)
            summary.cells.push_back(
                cell_summary(axes, BenchRun{0, a, m, s, n, 0, p}, cells[{p, m, n, a, s}]));
  for (std::size_t a = 0; a < axes.algorithms.size(); ++a) {
    const Accumulator& sums = per_algorithm[a];
    summary.totals.push_back({axes.algorithms[a], sums.runs, sums.successes,
                              mean_or_nan(sums.successes, sums.runs), sums.navigation_mean(),
                              sums.coverage_means()});
  }
  for (const auto& [name_a, name_b] : axes.pairs) {
    const std::size_t ia =
        static_cast<std::size_t>(std::find(axes.algorithms.begin(), axes.algorithms.end(), name_a) -
                                 axes.algorithms.begin());
    const std::size_t ib =
        static_cast<std::size_t>(std::find(axes.algorithms.begin(), axes.algorithms.end(), name_b) -
                                 axes.algorithms.begin());
    std::vector<std::pair<const RunRecord*, const RunRecord*>> all;
    std::vector<PairComparison> per_cell;
    for (std::size_t p = 0; p < axes.sweep_points.size(); ++p)
      for (std::size_t m = 0; m < axes.motions.size(); ++m)
        for (std::size_t n = 0; n < axes.noises.size(); ++n)
          for (std::size_t s = 0; s < axes.speeds.size(); ++s) {
            std::vector<std::pair<const RunRecord*, const RunRecord*>> paired;
            for (std::uint64_t seed = axes.first_seed; seed < axes.first_seed + axes.seed_count;
                 ++seed) {
              const auto ra = by_seed.find({p, m, n, s, seed, ia});
              const auto rb = by_seed.find({p, m, n, s, seed, ib});
              if (ra != by_seed.end() && rb != by_seed.end())
                paired.emplace_back(ra->second, rb->second);
            }
            all.insert(all.end(), paired.begin(), paired.end());
            const std::string point = sweep_label(axes.sweep_keys, axes.sweep_points[p]);
            per_cell.push_back(compare(
                name_a, name_b,
                fmt::format("{} / {} / {}{}", axes.motions[m], axes.noises[n],
                            speed_label(axes.speeds[s]), point.empty() ? "" : " / " + point),
                paired));
          }
    summary.pairs.push_back(compare(name_a, name_b, "all", all));
    summary.pairs.insert(summary.pairs.end(), per_cell.begin(), per_cell.end());
  }
  summary.warnings = fake_replicates(axes, records);
  return summary;
}

std::string summary_csv(const BenchSummary& summary) {
  std::string out = "motion,noise,algorithm,speed";
  for (const std::string& key : summary.axes.sweep_keys) out += "," + csv_cell(key);
  out +=
      ",runs,completed,successes,success_rate,success_low,success_high,"
      "min_obstacle_separation,time_in_collision,navigation_duration,mean_velocity,collisions_per_"
      "10_runs,"
      "replan_failures,crashed,overran,errors,agent_collision_free_rate,"
      "obstacle_collisions_per_10_runs,agent_collisions_per_10_runs,bounds_exits_per_10_runs,"
      "runs_with_obstacle_collision,runs_with_agent_collision,runs_with_bounds_exit,"
      "runs_not_arrived\n";
  for (const CellSummary& c : summary.cells) {
    out += fmt::format("{},{},{},{}", csv_cell(c.motion), csv_cell(c.noise), csv_cell(c.algorithm),
                       csv_number(c.speed));
    for (const std::string& value : c.sweep) out += "," + csv_cell(value);
    out += fmt::format(",{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                       c.runs, c.completed, c.successes, csv_number(c.success_rate),
                       csv_number(c.success_interval.low), csv_number(c.success_interval.high),
                       csv_number(c.min_obstacle_separation), csv_number(c.time_in_collision),
                       csv_number(c.navigation_duration), csv_number(c.mean_velocity),
                       csv_number(c.collisions_per_10_runs), csv_number(c.replan_failures),
                       c.crashed, c.overran, c.errors, csv_number(c.agent_collision_free_rate),
                       csv_number(c.obstacle_collisions_per_10_runs),
                       csv_number(c.agent_collisions_per_10_runs),
                       csv_number(c.bounds_exits_per_10_runs), c.runs_with_obstacle_collision,
                       c.runs_with_agent_collision, c.runs_with_bounds_exit, c.runs_not_arrived);
  }
  return out;
}

std::string pairs_csv(const BenchSummary& summary) {
  std::string out =
      "a,b,scope,paired_seeds,a_successes,b_successes,only_a,only_b,difference,p_value,navigation_"
      "change\n";
  for (const PairComparison& p : summary.pairs)
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", csv_cell(p.a), csv_cell(p.b),
                       csv_cell(p.scope), p.paired_seeds, p.a_successes, p.b_successes, p.only_a,
                       p.only_b, csv_number(p.difference), csv_number(p.p_value),
                       csv_number(p.navigation_change));
  return out;
}

namespace {

using CellValue = std::string (*)(const CellSummary&);

struct MetricColumn {
  const char* title;
  CellValue value;
};

const MetricColumn kTableColumns[] = {
    {"Success (%)", [](const CellSummary& c) { return percent(c.success_rate); }},
    {"Min. obstacle separation (m)",
     [](const CellSummary& c) { return fixed(c.min_obstacle_separation); }},
    {"Time within collision (s)", [](const CellSummary& c) { return fixed(c.time_in_collision); }},
    {"Avg navigation duration (s)",
     [](const CellSummary& c) { return fixed(c.navigation_duration); }},
    {"Avg velocity (m/s)", [](const CellSummary& c) { return fixed(c.mean_velocity); }},
    {"Collisions per 10 runs",
     [](const CellSummary& c) { return fixed(c.collisions_per_10_runs, 1); }},
};

/// What failed the cell's completed runs: with an obstacle collision, an agent collision, a bounds
/// exit, without arrival (a run may count under several).
std::string causes_cell(const CellSummary& c) {
  if (c.completed == 0) return "-";
  return fmt::format("{}/{}/{}/{}", c.runs_with_obstacle_collision, c.runs_with_agent_collision,
                     c.runs_with_bounds_exit, c.runs_not_arrived);
}

const CellSummary& cell_at(const BenchSummary& summary, std::size_t point, std::size_t motion,
                           std::size_t noise, std::size_t algorithm, std::size_t speed) {
  const BenchAxes& axes = summary.axes;
  return summary.cells[(((point * axes.motions.size() + motion) * axes.noises.size() + noise) *
                            axes.algorithms.size() +
                        algorithm) *
                           axes.speeds.size() +
                       speed];
}

std::string table_for_noise(const BenchSummary& summary, std::size_t point, std::size_t noise,
                            const std::vector<MetricColumn>& columns) {
  const BenchAxes& axes = summary.axes;
  std::string header = "| Obstacle motion | Method |";
  std::string rule = "|---|---|";
  for (const MetricColumn& column : columns)
    for (double speed : axes.speeds) {
      header += fmt::format(" {} {} |", column.title, speed_label(speed));
      rule += "---:|";
    }
  std::string out = header + "\n" + rule + "\n";
  for (std::size_t m = 0; m < axes.motions.size(); ++m)
    for (std::size_t a = 0; a < axes.algorithms.size(); ++a) {
      out += fmt::format("| {} | {} |", a == 0 ? axes.motions[m] : "", axes.algorithms[a]);
      for (const MetricColumn& column : columns)
        for (std::size_t s = 0; s < axes.speeds.size(); ++s)
          out += " " + column.value(cell_at(summary, point, m, noise, a, s)) + " |";
      out += "\n";
    }
  return out;
}

std::string wilson_cell(const CellSummary& c) {
  if (c.runs == 0) return "-";
  return fmt::format("{} [{}, {}] ({}/{})", percent(c.success_rate),
                     percent(c.success_interval.low), percent(c.success_interval.high), c.successes,
                     c.runs);
}

std::string totals_section(const BenchSummary& summary) {
  std::string out =
      "| Method | Runs | Successes | Success (%) | Avg navigation duration (s) "
      "|\n|---|---:|---:|---:|---:|\n";
  for (const AlgorithmTotal& t : summary.totals)
    out += fmt::format("| {} | {} | {} | {} | {} |\n", t.algorithm, t.runs, t.successes,
                       percent(t.success_rate, 1), fixed(t.navigation_duration));
  return out;
}

std::string coverage_section(const BenchSummary& summary) {
  std::set<double> lookaheads;
  for (const AlgorithmTotal& t : summary.totals)
    for (const CoverageAt& at : t.coverage) lookaheads.insert(at.lookahead);
  if (lookaheads.empty()) return "No forecast was scored against truth.\n";
  std::string out = "| Method |";
  std::string rule = "|---|";
  for (double lookahead : lookaheads) {
    out += fmt::format(" {} s: 1 sigma / 2 sigma (%) |", lookahead);
    rule += "---:|";
  }
  out += "\n" + rule + "\n";
  for (const AlgorithmTotal& t : summary.totals) {
    out += "| " + t.algorithm + " |";
    for (double lookahead : lookaheads) {
      const auto at = std::find_if(t.coverage.begin(), t.coverage.end(),
                                   [&](const CoverageAt& c) { return c.lookahead == lookahead; });
      out += at == t.coverage.end()
                 ? " - |"
                 : fmt::format(" {} / {} |", percent(at->one_sigma, 1), percent(at->two_sigma, 1));
    }
    out += "\n";
  }
  return out;
}

std::string pairs_section(const BenchSummary& summary) {
  if (summary.pairs.empty()) return "No pairs are named in the bench file.\n";
  std::string out =
      "| A | B | Scope | Paired seeds | A succeeded | B succeeded | Only A | Only B | Difference "
      "(points) | McNemar p | "
      "Navigation time, A vs B |\n|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const PairComparison& p : summary.pairs)
    out +=
        fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", p.a, p.b, p.scope,
                    p.paired_seeds, p.a_successes, p.b_successes, p.only_a, p.only_b,
                    std::isnan(p.difference) ? "-" : fmt::format("{:+.1f}", 100.0 * p.difference),
                    fixed(p.p_value, 3), signed_percent(p.navigation_change));
  return out;
}

std::string unfinished_section(const BenchSummary& summary) {
  if (summary.unfinished.empty()) return "Every recorded run completed.\n";
  const bool swept = !summary.axes.sweep_keys.empty();
  std::string out = std::string("| Method | Motion | Speed | Noise | Seed |") +
                    (swept ? " Sweep |" : "") + " Status | Detail |\n|---|---|---|---|---:|" +
                    (swept ? "---|" : "") + "---|---|\n";
  for (const RunRecord& r : summary.unfinished) {
    std::string detail = r.detail;
    std::replace(detail.begin(), detail.end(), '\n', ' ');
    std::replace(detail.begin(), detail.end(), '|', '/');
    out += fmt::format("| {} | {} | {} | {} | {} |{} {} | {} |\n", r.algorithm, r.motion,
                       speed_label(r.speed), r.noise, r.seed,
                       swept ? " " + sweep_label(summary.axes.sweep_keys, r.sweep) + " |" : "",
                       run_status_name(r.status), detail);
  }
  return out;
}

std::string warnings_section(const BenchSummary& summary) {
  std::string out;
  for (const std::string& warning : summary.warnings) out += "- " + warning + "\n";
  return out;
}

}  // namespace

std::string summary_markdown(const BenchSummary& summary) {
  const BenchAxes& axes = summary.axes;
  std::string out = "# Bench summary\n\n";
  out += fmt::format("{} of {} runs recorded ({} seeds from {}; {} not completed).",
                     summary.recorded_runs, summary.expected_runs, axes.seed_count, axes.first_seed,
                     summary.unfinished.size());
  if (summary.recorded_runs < summary.expected_runs)
    out += " **Incomplete: cells with fewer runs are marked by their counts.**";
  out += " Definitions: docs/benchmarks.md.\n";
  if (!summary.warnings.empty())
    out += "\n## Warnings: fake replicates\n\n" + warnings_section(summary);
  const std::vector<MetricColumn> columns(std::begin(kTableColumns), std::end(kTableColumns));
  const std::vector<MetricColumn> wilson = {{"Success % [95% Wilson] (s/n)", wilson_cell}};
  const std::vector<MetricColumn> causes = {
      {"Failed runs: obstacle/agent/bounds/not arrived", causes_cell}};
  for (std::size_t p = 0; p < axes.sweep_points.size(); ++p)
    for (std::size_t n = 0; n < axes.noises.size(); ++n) {
      const std::string point = sweep_label(axes.sweep_keys, axes.sweep_points[p]);
      out += fmt::format("\n## {}Noise: {}\n\n### Table 1 layout\n\n",
                         point.empty() ? "" : point + " / ", axes.noises[n]) +
             table_for_noise(summary, p, n, columns);
      out += "\n### Success rates with 95% Wilson intervals\n\n" +
             table_for_noise(summary, p, n, wilson);
      out +=
          "\n### Why runs failed (completed runs with an obstacle collision / an agent "
          "collision / a bounds exit / no arrival)\n\n" +
          table_for_noise(summary, p, n, causes);
    }
  out += "\n## Totals over the bench\n\n" + totals_section(summary);
  out +=
      "\n## Forecast coverage (truth inside the forecast's 1- and 2-sigma ellipsoids; calibrated: "
      "19.9 / 73.9)\n\n" +
      coverage_section(summary);
  out += "\n## Paired comparisons (same seeds)\n\n" + pairs_section(summary);
  out += "\n## Runs that did not complete\n\n" + unfinished_section(summary);
  return out;
}

}  // namespace foresight
