#include "view/bench_selection.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>

#include "bench/bench_directory.hpp"
#include "view/view_error.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

std::string trimmed(std::string_view text) {
  const std::size_t first = text.find_first_not_of(' ');
  if (first == std::string_view::npos) return {};
  const std::size_t last = text.find_last_not_of(' ');
  return std::string(text.substr(first, last - first + 1));
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(separator, begin);
    parts.push_back(trimmed(std::string_view(text).substr(begin, end - begin)));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

std::string speed_text(double speed) {
  return std::isnan(speed) ? "configured" : fmt::format("{}", speed);
}

/// "5", "5.0" or "5ms" as the speed of the axis it equals, or nullopt.
std::optional<std::size_t> speed_index(const BenchAxes& axes, std::string part) {
  if (part.size() > 2 && part.compare(part.size() - 2, 2, "ms") == 0) part.resize(part.size() - 2);
  double value = 0.0;
  const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
  if (part.empty() || error != std::errc() || end != part.data() + part.size()) return std::nullopt;
  for (std::size_t i = 0; i < axes.speeds.size(); ++i)
    if (std::abs(axes.speeds[i] - value) <= 1e-9 * std::max(1.0, std::abs(value))) return i;
  return std::nullopt;
}

template <typename T>
std::optional<std::size_t> name_index(const std::vector<T>& values, const std::string& part) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (values[i] == part) return i;
  return std::nullopt;
}

std::string listed(const std::vector<std::string>& values) {
  return fmt::format("{}", fmt::join(values, ", "));
}

std::string listed_speeds(const std::vector<double>& speeds) {
  std::vector<std::string> texts;
  for (const double s : speeds) texts.push_back(speed_text(s));
  return listed(texts);
}

/// The motion, speed and noise indices --cell names.
struct Cell {
  std::optional<std::size_t> motion, speed, noise;
};

Cell parse_cell(const BenchAxes& axes, const std::string& text) {
  Cell cell;
  if (!trimmed(text).empty())
    for (const std::string& part : split(text, '/')) {
      const std::optional<std::size_t> motion = name_index(axes.motions, part);
      const std::optional<std::size_t> noise = name_index(axes.noises, part);
      const std::optional<std::size_t> speed = speed_index(axes, part);
      const int matches = int{motion.has_value()} + int{noise.has_value()} + int{speed.has_value()};
      if (matches == 0)
        throw ViewError(fmt::format(
            "--cell: '{}' is none of the bench's motions ({}), speeds ({} m/s) or noise settings "
            "({})",
            part, listed(axes.motions), listed_speeds(axes.speeds), listed(axes.noises)));
      if (matches > 1)
        throw ViewError(fmt::format("--cell: '{}' names more than one axis of the bench", part));
      auto set = [&](std::optional<std::size_t>& slot, std::optional<std::size_t> value,
                     const char* axis) {
        if (!value) return;
        if (slot)
          throw ViewError(fmt::format("--cell names two {}s ('{}' is the second)", axis, part));
        slot = value;
      };
      set(cell.motion, motion, "motion");
      set(cell.speed, speed, "speed");
      set(cell.noise, noise, "noise setting");
    }
  auto single = [](std::optional<std::size_t>& slot, std::size_t size, const char* axis,
                   const std::string& values) {
    if (slot) return;
    if (size != 1)
      throw ViewError(
          fmt::format("--cell must name the {}: the bench has several ({})", axis, values));
    slot = 0;
  };
  single(cell.motion, axes.motions.size(), "motion", listed(axes.motions));
  single(cell.speed, axes.speeds.size(), "speed", listed_speeds(axes.speeds) + " m/s");
  single(cell.noise, axes.noises.size(), "noise setting", listed(axes.noises));
  return cell;
}

std::vector<std::string> cell_parts(const BenchAxes& axes, const BenchRun& run) {
  std::vector<std::string> parts;
  const std::string& motion = axes.motions[run.motion];
  const std::string& noise = axes.noises[run.noise];
  if (motion != "configured") parts.push_back(motion);
  if (!std::isnan(axes.speeds[run.speed]))
    parts.push_back(speed_text(axes.speeds[run.speed]) + " m/s");
  if (noise != "configured") parts.push_back(noise);
  parts.push_back(fmt::format("seed {}", run.seed));
  return parts;
}

}  // namespace

bool is_bench_directory(const std::string& directory) {
  return fs::is_regular_file(fs::path(directory) / "bench.json");
}

std::vector<SelectedRun> select_bench_runs(const std::string& directory,
                                           const BenchSelection& selection) {
  const BenchDirectory bench = BenchDirectory::existing(directory);
  const BenchAxes& axes = bench.axes();
  if (selection.algorithms.empty() || selection.algorithms.size() > 2)
    throw ViewError(
        fmt::format("--algorithms names one algorithm or two (an A/B pair); the "
                    "bench's are: {}",
                    listed(axes.algorithms)));
  const std::uint64_t last_seed = axes.first_seed + axes.seed_count - 1;
  if (selection.seed < axes.first_seed || selection.seed > last_seed)
    throw ViewError(fmt::format("--seed {} is not one of the bench's seeds ({} to {})",
                                selection.seed, axes.first_seed, last_seed));
  const Cell cell = parse_cell(axes, selection.cell);
  std::vector<SelectedRun> runs;
  for (const std::string& algorithm : selection.algorithms) {
    const std::optional<std::size_t> index = name_index(axes.algorithms, algorithm);
    if (!index)
      throw ViewError(fmt::format("--algorithms: '{}' is not one of the bench's algorithms ({})",
                                  algorithm, listed(axes.algorithms)));
    BenchRun run{0, *index, *cell.motion, *cell.speed, *cell.noise, selection.seed};
    run.index = canonical_index(axes, run);
    SelectedRun selected{algorithm, run_output_directory(axes, run, directory),
                         describe_run(axes, run), cell_parts(axes, run)};
    if (!fs::is_regular_file(fs::path(selected.directory) / "run.csv"))
      throw ViewError(fmt::format(
          "the bench in {} kept no log of {} (looked in {}): run the bench with --keep-logs into "
          "a new results directory (finished runs are not run again where they are)",
          directory, selected.description, selected.directory));
    runs.push_back(std::move(selected));
  }
  return runs;
}

}  // namespace foresight
