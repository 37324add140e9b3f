#include "view/view_command.hpp"

#include <fmt/format.h>

#include <cctype>
#include <filesystem>
#include <fstream>

#include "view/bench_selection.hpp"
#include "view/page_data.hpp"
#include "view/view_error.hpp"
#include "view/view_page.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

struct Source {
  std::string label;
  std::string directory;
};

std::string file_name_part(std::string text) {
  for (char& c : text)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '+')) c = '_';
  return text;
}

/// The runs to show, their labels, the title and the default page path.
struct Plan {
  std::vector<Source> sources;
  std::string title;
  std::string default_out;
};

Plan bench_plan(const ViewOptions& options) {
  const std::string& directory = options.inputs.front();
  if (options.inputs.size() > 1)
    throw ViewError(
        "a bench directory is viewed alone: name its runs with --cell, --seed and "
        "--algorithms");
  if (!options.seed) throw ViewError(directory + " is a bench directory: --seed is required");
  const std::vector<SelectedRun> runs =
      select_bench_runs(directory, {options.cell, *options.seed, options.algorithms});
  Plan plan;
  std::string labels;
  for (const SelectedRun& run : runs) {
    plan.sources.push_back({run.label, run.directory});
    labels += (labels.empty() ? "" : " vs ") + run.label;
  }
  const std::vector<std::string>& cell = runs.front().cell;
  plan.title = labels + " · " + fmt::format("{}", fmt::join(cell, ", "));
  // e.g. views/sinusoid_5_m_s_seed_4_MADER_vs_POF+MADER.html
  std::string name = fmt::format("{}", fmt::join(cell, "_"));
  for (const SelectedRun& run : runs) name += (&run == &runs.front() ? "_" : "_vs_") + run.label;
  plan.default_out = (fs::path(directory) / "views" / file_name_part(name + ".html")).string();
  return plan;
}

Plan directories_plan(const ViewOptions& options) {
  if (options.inputs.size() > 2) throw ViewError("foresight view shows one run or two");
  if (!options.cell.empty() || options.seed || !options.algorithms.empty())
    throw ViewError("--cell, --seed and --algorithms select runs of a bench directory; " +
                    options.inputs.front() + " is not one (it has no bench.json)");
  Plan plan;
  for (const std::string& directory : options.inputs) plan.sources.push_back({"", directory});
  plan.default_out = (fs::path(options.inputs.front()) /
                      (options.inputs.size() == 1 ? "view.html" : "compare.html"))
                         .string();
  return plan;
}

/// A label for each run of directories: its instances, with the directory when two are alike.
void label_runs(std::vector<ViewedRun>& runs) {
  for (ViewedRun& viewed : runs)
    if (viewed.label.empty()) viewed.label = instances_label(viewed.run);
  if (runs.size() == 2 && runs[0].label == runs[1].label)
    for (ViewedRun& viewed : runs)
      viewed.label += " (" + fs::path(viewed.run.directory).filename().string() + ")";
}

std::string default_title(const std::vector<ViewedRun>& runs) {
  std::string title;
  for (const ViewedRun& viewed : runs) title += (title.empty() ? "" : " vs ") + viewed.label;
  const RecordedRun& first = runs.front().run;
  title += fmt::format(" · seed {}", first.seed);
  if (runs.size() == 2 && runs[1].run.seed != first.seed)
    title += fmt::format(" and {}", runs[1].run.seed);
  if (!first.config.empty()) title += " · " + fs::path(first.config).filename().string();
  return title;
}

void write_page(const std::string& path, const std::string& page) {
  const fs::path target(path);
  std::error_code error;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), error);
  std::ofstream file(target, std::ios::binary | std::ios::trunc);
  file.write(page.data(), static_cast<std::streamsize>(page.size()));
  file.close();
  if (!file) throw ViewError("cannot write the page " + path + " (check --out)");
}

}  // namespace

CLI::App* add_view_subcommand(CLI::App& app, ViewOptions& options) {
  CLI::App* view = app.add_subcommand(
      "view",
      "Write a run (or two, or an A/B pair of a bench) as one self-contained HTML page with an "
      "interactive 3D replay.");
  view->add_option("inputs", options.inputs,
                   "RUN_DIR [RUN_DIR2] (run output directories with a run_log), or BENCH_DIR (a "
                   "bench's results directory, with --cell, --seed and --algorithms).")
      ->required()
      ->check(CLI::ExistingDirectory);
  view->add_option("--out", options.out,
                   "The page to write (default: view.html in RUN_DIR, compare.html for two runs, "
                   "views/<cell>_seed_N_<A>_vs_<B>.html in BENCH_DIR).");
  view->add_option("--config", options.config,
                   "The pipeline file for the perception spheres, static boxes and arena "
                   "(default: the one the run log names).");
  view->add_option("--cell", options.cell,
                   "Bench: MOTION/SPEED/NOISE, in any order; an axis with one value may be left "
                   "out.");
  view->add_option("--seed", options.seed, "Bench: the seed.");
  view->add_option("--algorithms", options.algorithms, "Bench: one algorithm, or two (A B).")
      ->expected(1, 2);
  view->add_option("--truth-step", options.truth_step,
                   "s between the true states the page holds (it interpolates between them).")
      ->check(CLI::PositiveNumber);
  view->add_option("--forecast-points", options.forecast_points,
                   "Grid points of each forecast the page holds, at most.")
      ->check(CLI::Range(2, 1000));
  view->add_option("--forecast-interval", options.forecast_interval,
                   "Keep a forecast of an agent and obstacle only when made at least this many s "
                   "after the last one kept (0: every one).")
      ->check(CLI::NonNegativeNumber);
  view->add_option("--max-forecast-points", options.max_forecast_points,
                   "Past this many forecast points the page keeps every k-th forecast (0: no "
                   "limit).");
  view->add_option("--max-candidate-points", options.max_candidate_points,
                   "Past this many samples of committed candidates the page keeps every k-th "
                   "committed candidate of each agent (0: no limit).");
  return view;
}

int view_command(const ViewOptions& options, std::ostream& out) {
  const Plan plan =
      is_bench_directory(options.inputs.front()) ? bench_plan(options) : directories_plan(options);
  ReadOptions read;
  read.forecast_interval = options.forecast_interval;
  std::vector<ViewedRun> runs;
  for (const Source& source : plan.sources) {
    ViewedRun viewed;
    viewed.label = source.label;
    viewed.run = read_recorded_run(source.directory, read);
    viewed.layers = pipeline_layers(
        viewed.run, options.config.empty()
                        ? locate_pipeline_file(viewed.run.config, viewed.run.directory)
                        : options.config);
    runs.push_back(std::move(viewed));
  }
  label_runs(runs);
  const std::string title = plan.title.empty() ? default_title(runs) : plan.title;
  PageOptions page_options;
  page_options.truth_step = options.truth_step;
  page_options.forecast_points = options.forecast_points;
  page_options.max_forecast_points = options.max_forecast_points;
  page_options.max_candidate_points = options.max_candidate_points;
  const std::string page = view_page_html(page_data(runs, title, page_options), title);
  const std::string path = options.out.empty() ? plan.default_out : options.out;
  write_page(path, page);
  out << fmt::format("wrote {} ({:.1f} MB): {}\n", path, static_cast<double>(page.size()) / 1e6,
                     title);
  for (const ViewedRun& viewed : runs) {
    out << fmt::format("  {}: {} agents, {} obstacles, {} plans, {} forecasts, from {}\n",
                       viewed.label, viewed.run.agents.size(), viewed.run.obstacles.size(),
                       viewed.run.plans.size(), viewed.run.forecasts.size(), viewed.run.directory);
    if (!viewed.layers.note.empty()) out << "  note: " << viewed.layers.note << "\n";
    const PageThinning thinning = page_thinning(viewed.run, page_options);
    if (thinning.forecasts > 1 || thinning.committed_candidates > 1)
      out << fmt::format(
          "  to fit the page's budgets it holds 1 in {} forecasts of each agent and obstacle and "
          "1 in {} committed candidates of each agent (--max-forecast-points, "
          "--max-candidate-points)\n",
          thinning.forecasts, thinning.committed_candidates);
  }
  out << "  open it in a browser: file://" << fs::absolute(path).lexically_normal().string()
      << "\n";
  return 0;
}

}  // namespace foresight
