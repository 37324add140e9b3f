// The data a replay page holds: one or two recorded runs made into JSON for the page's script
// (framework/view/page/viewer.js reads it; docs/viewer.md describes the page).
//
// What the page needs, at a size a browser loads in a second or two: the true states at most
// every `truth_step` s (the page interpolates between them with cubic Hermite splines on the
// logged velocities, to well under a millimetre on the simulation's smooth motions), each
// forecast's hypotheses at up to `forecast_points` grid points with their 1-sigma ellipsoids as
// orientation and radii, each plan with its outcome and its candidate's samples, the contacts
// found at the logged steps, the metrics, and the pipeline's layers. True positions are rounded
// to 0.1 mm, velocities to 1 mm/s, times to 0.1 ms, what is only drawn to 1 mm.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "view/pipeline_layers.hpp"
#include "view/recorded_run.hpp"

namespace foresight {

struct ViewedRun {
  std::string label;  ///< how the page names the run (an algorithm, or the instances it flew)
  RecordedRun run;
  PipelineLayers layers;
};

/// What a page holds at most. A long run with many agents logs more than a browser loads in a
/// second or two; past these budgets the page keeps every k-th forecast of each agent and
/// obstacle, and every k-th committed candidate of each agent (refused candidates, the events a
/// replay is looked at for, are all kept), with the smallest k that fits, and says so.
struct PageOptions {
  double truth_step = 0.05;                   ///< s, > 0
  std::size_t forecast_points = 12;           ///< >= 2: the first, the last, and evenly between
  std::size_t max_forecast_points = 60000;    ///< grid points over all forecasts; 0: no limit
  std::size_t max_candidate_points = 120000;  ///< committed candidates' samples; 0: no limit
};

/// How much a page was thinned to fit PageOptions' budgets (1: not at all).
struct PageThinning {
  std::size_t forecasts = 1;             ///< every k-th forecast of an (agent, obstacle) pair
  std::size_t committed_candidates = 1;  ///< every k-th committed candidate of an agent
};

/// The thinning `run` needs to fit `options`.
PageThinning page_thinning(const RecordedRun& run, const PageOptions& options);

/// The page's data for `runs` (one, or two on one clock). Throws ViewError for options out of
/// range and for runs whose truth is not logged at common steps (logged_contacts.hpp).
nlohmann::json page_data(const std::vector<ViewedRun>& runs, const std::string& title,
                         const PageOptions& options);

/// "pof/mader": the distinct predictor/planner instances of a run's agents, for its label.
std::string instances_label(const RecordedRun& run);

}  // namespace foresight
