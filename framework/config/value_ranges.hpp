// The ranges of the pipeline's and bench's own values, in one place: every number the host reads
// has a bound that keeps the work of a run finite and its arithmetic exact enough (a coordinate of
// 1e308 would make a route's length infinite; a speed of 1e200 m/s a contact scan that never
// ends). They are generous: every scenario of the paper, and a flight arena, sits well inside.
// docs/config-reference.md states each of them. Internal to foresight_config.
#pragma once

#include <cstddef>
#include <cstdint>

#include "foresight/world_bounds.hpp"

namespace foresight::detail {

/// m: every coordinate of a point in the world (start, goal, anchor, box centre, samples): the
/// SDK's, which planners' position bounds rely on.
using foresight::kMaxCoordinate;
/// m: body sizes and distances (obstacle and box edges, radii, ranges, jitter, amplitudes).
inline constexpr double kMaxLength = 1e4;
/// m/s: obstacle speeds (a path's retimed speed too) and the layout's nominal agent speed.
inline constexpr double kMaxSpeed = 1e3;
/// m/s^2: the layout's nominal agent acceleration.
inline constexpr double kMaxAcceleration = 1e4;
/// s: every time and duration (max_duration, latencies, delays, periods, lookaheads).
inline constexpr double kMaxTime = 1e7;
/// s: the shortest clock step. The run loop compares times to 1e-9 s; a step far above that keeps
/// every step instant distinct.
inline constexpr double kMinStep = 1e-6;
/// The largest first id of the layout or a group: keeps first_id + count far from overflow.
inline constexpr double kMaxFirstId = 1e12;
/// rad: a phase or heading deviation.
inline constexpr double kMaxAngle = 1e6;

/// Characters of a name (agents, instances, plugins, bench algorithms and noise settings).
inline constexpr std::size_t kMaxNameLength = 64;
/// Characters of a path or of one muparser expression.
inline constexpr std::size_t kMaxPathLength = 4096;
inline constexpr std::size_t kMaxExpressionLength = 1000;

/// Entries of the pipeline's lists and mappings.
inline constexpr std::size_t kMaxAgents = 1000;
inline constexpr std::size_t kMaxListedObstacles = 10000;
inline constexpr std::size_t kMaxStaticBoxes = 10000;
inline constexpr std::int64_t kMaxLayoutCount = 100000;
inline constexpr std::size_t kMaxInstances = 100;  ///< per section (predictors, planners, outputs)
inline constexpr std::size_t kMaxLookaheads = 100;
inline constexpr std::size_t kMaxPluginPaths = 100;
inline constexpr std::size_t kMaxListItems = 10000;  ///< elements of one plugin parameter's list
inline constexpr std::size_t kMaxMappingEntries = 1000;  ///< keys of any one mapping

/// Entries of a bench's axes.
inline constexpr std::size_t kMaxBenchAlgorithms = 100;
inline constexpr std::size_t kMaxBenchMotions = 100;
inline constexpr std::size_t kMaxBenchSpeeds = 100;
inline constexpr std::size_t kMaxBenchNoises = 100;
/// s: the longest wall time a bench may give one run.
inline constexpr double kMaxRunTimeLimit = 7 * 24 * 3600.0;
/// Runs in one bench: a bench's `limits.max_runs` defaults to this.
inline constexpr std::int64_t kDefaultMaxBenchRuns = 1'000'000;

/// Bytes of a pipeline or bench file: parsing costs about half a second per MiB, and the largest
/// shipped file is a few kilobytes.
inline constexpr std::size_t kMaxConfigFileBytes = 1 << 20;

}  // namespace foresight::detail
