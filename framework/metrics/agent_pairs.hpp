// Agent pairs worth a contact scan in one recorded interval, found by a sweep along x instead of
// by trying all N (N - 1) / 2 of them: what keeps the referee of a swarm from growing with the
// square of its size.
//
// The contact scan (contact_scan.hpp) bounds how far a relative offset moves within [t0, t1] by
// D = kDisplacementSafety * (t1 - t0) * max(|rate(t0)|, |rate(t1)|, chord speed). Each agent gets
// the same bound on its own motion, its reach R (contact_scan.hpp's motion_reach()); a pair's D is
// at most R_a + R_b, and its separation at either end is at least gap = |start_a - start_b| - R_a -
// R_b. A pair whose gap exceeds both its contact distance (r_a + r_b) and both agents' closest
// approaches so far is one the scan would find contact-free at once (its end-point clearances
// already exceed D), would not refine (its lower bound on separation beats neither running
// minimum), and whose two samples lower no minimum: skipping it changes no result.
//
// The sweep sorts the agents by x and looks, from each agent, at the agents whose x is within
// that agent's window, R + R_max + max(r + r_max, closest approach): every pair that is not
// skippable lies within the window of one of its two agents. Its cost is O(N log N) plus the
// agents inside the windows, which in a swarm is the agents near one another.
#pragma once

#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "foresight/types.hpp"

namespace foresight::detail {

/// One agent over one interval, as the sweep sees it.
struct SweptAgent {
  Vec3 start = Vec3::Zero();  ///< position at the interval's start
  double reach = 0.0;         ///< bound on its distance from `start` within the interval
  double radius = 0.0;
  /// Its closest approach to any other agent recorded so far (infinity before any).
  double closest_approach = std::numeric_limits<double>::infinity();
};

/// The pairs (first < second) that cannot be skipped (the header comment says when one can), in
/// lexicographic order. With any start or reach not finite, every pair (the scan then reports the
/// bad motion).
std::vector<std::pair<std::size_t, std::size_t>> near_agent_pairs(
    const std::vector<SweptAgent>& agents);

/// Whether the pair must be scanned: its gap is at most its contact distance or either closest
/// approach (the test the sweep applies to the pairs inside a window).
bool must_scan(const SweptAgent& a, const SweptAgent& b);

}  // namespace foresight::detail
