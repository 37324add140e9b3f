// The search keeps its node pool, open list and voxel set between runs: once warmed up, a run
// allocates only the solution it returns. Counted with a replaced global operator new that
// counts only while a test arms it.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "search/octopus_search.hpp"
#include "spline/spline_basis.hpp"

namespace {

std::atomic<bool> g_counting{false};
std::atomic<std::size_t> g_allocations{0};

}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load()) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// GCC sees free() on what `new` returned; here `new` is the malloc above, so the pair matches.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace foresight::mader {
namespace {

Eigen::Matrix3Xd box_corners(const Vec3& centre, const Vec3& half) {
  Eigen::Matrix3Xd corners(3, 8);
  for (int k = 0; k < 8; ++k) {
    const Vec3 sign((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
    corners.col(k) = centre + sign.cwiseProduct(half);
  }
  return corners;
}

TEST(Allocation, AWarmSearchAllocatesOnlyItsSolution) {
  const planners::SplineBasis basis(5);
  SplineProblem problem;
  problem.basis = &basis;
  problem.goal = Vec3(3.5, 0.0, 0.0);
  problem.limits.v_max = Vec3::Constant(2.0);
  problem.limits.a_max = Vec3::Constant(4.0);
  problem.grid = {0.0, 0.8, 5};
  for (const double y : {-0.6, 0.0, 0.6}) {
    problem.obstacles.emplace_back(5, box_corners(Vec3(1.8, y, 0.0), Vec3(0.2, 0.3, 0.6)));
  }
  OctopusSearch search({});
  for (int warm_up = 0; warm_up < 2; ++warm_up) search.run(problem, Deadline::never(), 21);

  g_allocations = 0;
  g_counting = true;
  const std::optional<SplineSolution> solution = search.run(problem, Deadline::never(), 21);
  g_counting = false;

  ASSERT_TRUE(solution.has_value());
  ASSERT_TRUE(solution->collision_free);
  EXPECT_GT(search.stats().expansions, 1u);
  // The control points, the plane table and one plane row per obstacle.
  EXPECT_EQ(g_allocations.load(), 2 + problem.obstacles.size());
}

}  // namespace
}  // namespace foresight::mader
