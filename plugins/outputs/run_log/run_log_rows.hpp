// The rows of the run log's long-format CSV (run.csv), one record per row.
//
// Columns: record,t,agent,object,k,x,y,z,vx,vy,vz,cov_xx,cov_xy,cov_xz,cov_yy,cov_yz,cov_zz,extra
//   agent        true vehicle state at a step: t, agent, x..z, vx..vz
//   obstacle     true obstacle state at a step: t, object = obstacle id, x..z, vx..vz
//   measurement  what sensing delivered, before any perception gate: t = its time, object,
//                x..z, cov_* = its covariance R
//   estimate     one measurement an agent's track was given and the filter's estimate after it
//                (TrackFilter::estimate(); for a rejected measurement, the estimate it left
//                unchanged): t = the measurement's time, agent, object, x..z and vx..vz = the
//                estimated position and velocity, cov_* = their position covariance, extra =
//                outcome:NIS (e.g. "accepted:0.83", "rejected_outlier:31.2"; a track's first
//                measurement is "accepted:nan")
//   forecast     one grid point of an agent's forecast of an obstacle: t = the point's time
//                (start + k * step, so the k = 0 row's t is when the forecast was made), agent,
//                object, k = grid index, x..z = mean there, cov_* = position covariance there,
//                extra = inflation radius there
//   plan         one plan() call: t = when planning started, agent, extra = status:committed or
//                status:kept: reason (e.g. "exact:committed", "infeasible:kept: no solution ...")
//   candidate    one sample of the trajectory the plan row just before it (same agent) proposed,
//                committed or not: t = the sample's time (candidate_points of them, evenly from
//                the trajectory's start to its end), agent, k = sample index, x..z = position;
//                on the k = 0 row extra = when the host decided on it (committed or refused;
//                candidate_rows.hpp). Plans without a trajectory have none.
//   hull         one vertex of the planner's hull of the candidate over one collision interval
//                (PlanResult::geometry, recorded by planners asked for it, e.g. mader's
//                record_geometry), after the candidate rows: t = the interval's start, agent,
//                object = the hull's index (the interval's), k = vertex index, x..z = the vertex,
//                extra = the interval's end (geometry_rows.hpp)
//   plane        one separating plane the planner kept for the candidate, after its hulls: t =
//                the interval's start, agent, object = the obstacle's id (the other agent's
//                index, the static box's index), k = the hull's index, x..z = the unit normal n
//                (n . x + d < 0 on the agent's side), vx..vz = the plane's point p nearest the
//                hull's centroid (d = -n . p), extra = what it separates from and the interval's
//                end ("obstacle:1.35", "agent:1.35", "static_box:1.35")
// Fields that do not apply to a record are empty. Readers skip records they do not know, so new
// kinds can be added without breaking them. Numbers are written as the shortest text that
// reads back to the same double (fmt's "{}"; nan and inf as such), so identical runs give
// byte-identical files. Text fields are quoted as RFC 4180 says when they hold a comma, a quote
// or a line break.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "foresight/run_bounds.hpp"
#include "foresight/types.hpp"

namespace foresight::detail {

inline constexpr std::string_view kRunLogHeader =
    "record,t,agent,object,k,x,y,z,vx,vy,vz,cov_xx,cov_xy,cov_xz,cov_yy,cov_yz,cov_zz,extra\n";

struct RunLogRow {
  RunLogRow(std::string_view record_name, double row_time, std::string_view agent_name = {})
      : record(record_name), time(row_time), agent(agent_name) {}

  std::string_view record;
  double time = 0.0;
  std::string_view agent;
  std::optional<ObstacleId> object;
  std::optional<std::size_t> k;
  const Vec3* position = nullptr;
  const Vec3* velocity = nullptr;
  const Mat3* covariance = nullptr;
  std::optional<double> extra_number;
  std::string_view extra_text;
};

/// Appends `row` to `out` as one CSV line.
void append_row(const RunLogRow& row, std::string& out);

/// Bytes of one agent or obstacle row, a little above the longest of the main job's (about 124
/// on average, 163 at most), for the estimate below.
inline constexpr double kTruthRowBytes = 160.0;

/// The bytes of the truth rows of a run: its agents and `obstacles` at step 0 and every
/// `truth_every`-th step after, kTruthRowBytes each.
double estimated_truth_bytes(const RunBounds& run, std::size_t obstacles, std::int64_t truth_every);

}  // namespace foresight::detail
