#include "view/page_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "foresight/version.hpp"
#include "view/ellipsoid.hpp"
#include "view/logged_contacts.hpp"
#include "view/view_error.hpp"

namespace foresight {
namespace {

using Json = nlohmann::json;

// Units the page's numbers are rounded to (as 1 / unit): 0.1 mm for the true positions, 1 mm/s,
// 0.1 ms; 1 mm for what is only drawn (forecast means and radii, the candidates' samples) and
// 1e-3 for the unit quaternions of the ellipsoids.
constexpr double kPositionScale = 1e4;
constexpr double kVelocityScale = 1e3;
constexpr double kTimeScale = 1e4;
constexpr double kSampleScale = 1e3;
constexpr double kRotationScale = 1e3;

/// v rounded to 1 / scale; round(v * scale) / scale is the double nearest the decimal, which
/// JSON then writes in the fewest digits. NaN stays NaN (JSON null).
double rounded(double v, double scale) { return std::round(v * scale) / scale; }

void append(Json& list, const Vec3& v, double scale) {
  for (int i = 0; i < 3; ++i) list.push_back(rounded(v(i), scale));
}

Json vector(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json box(const AxisAlignedBox& b) {
  return {{"center", vector(b.center)}, {"half_extent", vector(b.half_extent)}};
}

/// The logged samples at most every `step` s apart (within 1e-9 s), always the first and last.
Json thinned_truth(const TimedPath& path, double step) {
  Json t = Json::array(), p = Json::array(), v = Json::array();
  const std::size_t n = path.times.size();
  double last = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (path.times[i] < last + step - 1e-9 && i + 1 != n) continue;
    last = path.times[i];
    t.push_back(rounded(path.times[i], kTimeScale));
    append(p, path.positions[i], kPositionScale);
    append(v, path.velocities[i], kVelocityScale);
  }
  return {{"t", t}, {"p", p}, {"v", v}};
}

/// Up to `count` indices of [0, n): the first, the last and evenly spaced between.
std::vector<std::size_t> picked_points(std::size_t n, std::size_t count) {
  std::vector<std::size_t> picks;
  if (n <= count) {
    for (std::size_t i = 0; i < n; ++i) picks.push_back(i);
    return picks;
  }
  for (std::size_t j = 0; j < count; ++j)
    picks.push_back(static_cast<std::size_t>(
        std::llround(static_cast<double>(j * (n - 1)) / static_cast<double>(count - 1))));
  return picks;
}

Json hypothesis_json(const ForecastHypothesis& h, double start, std::size_t points) {
  Json dt = Json::array(), mean = Json::array(), ellipsoids = Json::array();
  for (const std::size_t k : picked_points(h.means.size(), points)) {
    dt.push_back(rounded(h.times[k] - start, kTimeScale));
    append(mean, h.means[k], kSampleScale);
    const Ellipsoid e = one_sigma_ellipsoid(h.covariances[k]);
    for (const double q :
         {e.orientation.x(), e.orientation.y(), e.orientation.z(), e.orientation.w()})
      ellipsoids.push_back(rounded(q, kRotationScale));
    append(ellipsoids, e.radii, kSampleScale);
  }
  return {{"weight", h.weight}, {"dt", dt}, {"mean", mean}, {"ellipsoids", ellipsoids}};
}

Json forecast_json(const RecordedRun& run, const RecordedForecast& f, std::size_t points) {
  Json hypotheses = Json::array();
  for (const ForecastHypothesis& h : f.hypotheses)
    hypotheses.push_back(hypothesis_json(h, f.start_time, points));
  return {{"agent", f.agent},
          {"obstacle", *run.obstacle_index(f.obstacle)},
          {"t0", rounded(f.start_time, kTimeScale)},
          {"hypotheses", hypotheses}};
}

/// The planner's hulls of a plan: each {t: [start, end], v: [x, y, z, ...]}.
Json hulls_json(const RecordedPlan& plan) {
  Json hulls = Json::array();
  for (const RecordedHull& h : plan.hulls) {
    Json vertices = Json::array();
    for (const Vec3& v : h.vertices) append(vertices, v, kSampleScale);
    hulls.push_back(
        {{"t", {rounded(h.start, kTimeScale), rounded(h.end, kTimeScale)}}, {"v", vertices}});
  }
  return hulls;
}

/// The planner's separating planes of a plan: {hull, from, id, n: unit normal, p: a point}.
Json planes_json(const RecordedPlan& plan) {
  Json planes = Json::array();
  for (const RecordedPlane& p : plan.planes) {
    Json normal = Json::array(), point = Json::array();
    append(normal, p.normal, kRotationScale);
    append(point, p.point, kSampleScale);
    planes.push_back({{"hull", p.hull ? Json(*p.hull) : Json(nullptr)},
                      {"from", p.from},
                      {"id", p.id},
                      {"n", normal},
                      {"p", point}});
  }
  return planes;
}

/// A plan; its candidate's samples (and the planner's geometry) only `with_samples`.
Json plan_json(const RecordedPlan& plan, bool with_samples) {
  Json times = Json::array(), samples = Json::array();
  for (std::size_t i = 0; with_samples && i < plan.samples.size(); ++i) {
    times.push_back(rounded(plan.sample_times[i], kTimeScale));
    append(samples, plan.samples[i], kSampleScale);
  }
  Json json = {{"agent", plan.agent},
               {"t", rounded(plan.time, kTimeScale)},
               {"decided", plan.decided ? Json(rounded(*plan.decided, kTimeScale)) : Json(nullptr)},
               {"status", plan.status},
               {"committed", plan.committed},
               {"reason", plan.reason},
               {"st", times},
               {"sp", samples}};
  if (with_samples && !plan.hulls.empty()) json["hulls"] = hulls_json(plan);
  if (with_samples && !plan.planes.empty()) json["planes"] = planes_json(plan);
  return json;
}

Json contact_json(const LoggedContact& c) {
  return {{"agent", c.agent},
          {"kind", c.with_agent ? "agent" : "obstacle"},
          {"other", c.other},
          {"start", rounded(c.start, kTimeScale)},
          {"end", rounded(c.end, kTimeScale)}};
}

Json agent_json(const RecordedAgent& a, const PipelineLayers& layers, double truth_step) {
  const auto range = layers.perception_ranges.find(a.name);
  return {{"name", a.name},
          {"radius", a.radius},
          {"start", vector(a.start)},
          {"goal", vector(a.goal)},
          {"predictor", a.predictor},
          {"planner", a.planner},
          {"perception_range",
           range == layers.perception_ranges.end() ? Json(nullptr) : Json(range->second)},
          {"truth", thinned_truth(a.truth, truth_step)}};
}

/// The first and last logged time of any agent or obstacle.
std::pair<double, double> time_span(const RecordedRun& run) {
  double first = std::numeric_limits<double>::infinity();
  double last = -first;
  auto widen = [&](const TimedPath& path) {
    if (path.times.empty()) return;
    first = std::min(first, path.times.front());
    last = std::max(last, path.times.back());
  };
  for (const RecordedAgent& a : run.agents) widen(a.truth);
  for (const RecordedObstacle& o : run.obstacles) widen(o.truth);
  if (first > last) first = last = 0.0;
  return {first, last};
}

/// The interval between the log's truth rows (its step times truth_every), from the first two.
double logged_truth_step(const RecordedRun& run) {
  if (run.agents.empty() || run.agents.front().truth.times.size() < 2) return run.step;
  return run.agents.front().truth.times[1] - run.agents.front().truth.times[0];
}

/// The smallest k with total / k <= budget (1 when it fits).
std::size_t stride_for(std::size_t total, std::size_t budget) {
  return budget == 0 || total <= budget ? 1 : (total + budget - 1) / budget;
}

Json run_json(const ViewedRun& viewed, const PageOptions& options) {
  const RecordedRun& run = viewed.run;
  const PageThinning thinning = page_thinning(run, options);
  Json agents = Json::array(), obstacles = Json::array(), forecasts = Json::array(),
       plans = Json::array(), contacts = Json::array();
  for (const RecordedAgent& a : run.agents)
    agents.push_back(agent_json(a, viewed.layers, options.truth_step));
  for (const RecordedObstacle& o : run.obstacles)
    obstacles.push_back({{"id", o.id},
                         {"half_extent", vector(o.half_extent)},
                         {"truth", thinned_truth(o.truth, options.truth_step)}});
  std::map<std::pair<std::size_t, ObstacleId>, std::size_t> made;  // forecasts so far, per pair
  for (const RecordedForecast& f : run.forecasts)
    if (made[{f.agent, f.obstacle}]++ % thinning.forecasts == 0)
      forecasts.push_back(forecast_json(run, f, options.forecast_points));
  std::vector<std::size_t> commits(run.agents.size(), 0);
  for (const RecordedPlan& p : run.plans) {
    const bool thinned_out = p.committed && !p.samples.empty() &&
                             commits[p.agent]++ % thinning.committed_candidates != 0;
    plans.push_back(plan_json(p, !thinned_out));
  }
  for (const LoggedContact& c : logged_contacts(run)) contacts.push_back(contact_json(c));
  Json static_boxes = Json::array(), arenas = Json::array();
  for (const AxisAlignedBox& b : viewed.layers.static_boxes) static_boxes.push_back(box(b));
  for (const AxisAlignedBox& b : viewed.layers.arenas) arenas.push_back(box(b));
  const auto [first, last] = time_span(run);
  return {{"label", viewed.label},
          {"directory", run.directory},
          {"seed", run.seed},
          {"config", run.config},
          {"step", run.step},
          {"logged_truth_step", rounded(logged_truth_step(run), kTimeScale)},
          {"time", {rounded(first, kTimeScale), rounded(last, kTimeScale)}},
          {"agents", agents},
          {"obstacles", obstacles},
          {"forecasts", forecasts},
          {"plans", plans},
          {"contacts", contacts},
          {"layers",
           {{"static_boxes", static_boxes}, {"arenas", arenas}, {"note", viewed.layers.note}}},
          {"thinning",
           {{"forecasts", thinning.forecasts},
            {"committed_candidates", thinning.committed_candidates}}},
          {"summary", run.summary},
          {"timing", run.timing}};
}

}  // namespace

PageThinning page_thinning(const RecordedRun& run, const PageOptions& options) {
  std::size_t forecast_points = 0, candidate_points = 0;
  for (const RecordedForecast& f : run.forecasts)
    for (const ForecastHypothesis& h : f.hypotheses)
      forecast_points += std::min(h.means.size(), options.forecast_points);
  for (const RecordedPlan& p : run.plans)
    if (p.committed) candidate_points += p.samples.size();
  PageThinning thinning;
  thinning.forecasts = stride_for(forecast_points, options.max_forecast_points);
  thinning.committed_candidates = stride_for(candidate_points, options.max_candidate_points);
  return thinning;
}

std::string instances_label(const RecordedRun& run) {
  std::set<std::string> seen;
  std::string label;
  for (const RecordedAgent& a : run.agents) {
    const std::string pair = a.predictor + "/" + a.planner;
    if (seen.insert(pair).second) label += (label.empty() ? "" : ", ") + pair;
  }
  return label;
}

Json page_data(const std::vector<ViewedRun>& runs, const std::string& title,
               const PageOptions& options) {
  if (runs.empty() || runs.size() > 2)
    throw ViewError(fmt::format("a page shows one run or two, not {}", runs.size()));
  if (!(options.truth_step > 0.0 && std::isfinite(options.truth_step)))
    throw ViewError(fmt::format("--truth-step must be a time > 0 s, not {}", options.truth_step));
  if (options.forecast_points < 2)
    throw ViewError(
        fmt::format("--forecast-points must be at least 2 (the first and the last), "
                    "not {}",
                    options.forecast_points));
  Json list = Json::array();
  for (const ViewedRun& run : runs) list.push_back(run_json(run, options));
  return {{"format", 1},
          {"title", title},
          {"generator", std::string("foresight ") + kVersion},
          {"runs", list}};
}

}  // namespace foresight
