// Built with EIGEN_RUNTIME_NO_MALLOC (and without NDEBUG, so Eigen's guard asserts) together
// with its own copy of separator.cpp: any Eigen heap allocation inside a guarded call aborts.
// A replaced global operator new counts every other allocation (std containers and the like).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "separation/separator.hpp"

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "this test must be compiled with EIGEN_RUNTIME_NO_MALLOC"
#endif

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// GCC pairs the inlined replacement delete's free() with new-expressions elsewhere and warns of a
// mismatch; the replacement pair is consistent (malloc/free), so the warning does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace foresight::mader {
namespace {

constexpr std::uint64_t kSeed = 4242;

Eigen::Matrix3Xd cloud(int count, const Eigen::Vector3d& centre, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 0.3);
  Eigen::Matrix3Xd p(3, count);
  for (int i = 0; i < count; ++i)
    p.col(i) = centre + Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  return p;
}

// MADER's shapes: 4 own vertices (a fixed-size matrix, as the search holds them) against obstacle
// hulls of 16 to 128 vertices, separated and intersecting.
TEST(SeparatorNoMalloc, CallsDoNotAllocate) {
  std::mt19937_64 rng(kSeed);
  Separator separator;
  const Eigen::Matrix<double, 3, 4> own = cloud(4, Eigen::Vector3d::Zero(), rng);
  int planes = 0;
  for (const int size : {16, 64, 128}) {
    for (const double distance : {0.0, 0.5, 3.0}) {
      const Eigen::Matrix3Xd obstacle = cloud(size, Eigen::Vector3d(distance, 0.0, 0.0), rng);
      const long before = g_allocations.load();
      Eigen::internal::set_is_malloc_allowed(false);
      const bool separated = separator.separate(obstacle, own).has_value();
      const double gap = separator.distance(obstacle.leftCols(size / 2), own);
      Eigen::internal::set_is_malloc_allowed(true);
      EXPECT_EQ(g_allocations.load(), before)
          << size << " obstacle points at " << distance << ", seed " << kSeed;
      EXPECT_GE(gap, 0.0);
      planes += separated ? 1 : 0;
    }
  }
  EXPECT_GT(planes, 0);
  EXPECT_LT(planes, 9);
}

// The guard itself works: a dynamic Eigen temporary inside the window is caught.
TEST(SeparatorNoMalloc, GuardCatchesAnEigenAllocation) {
  EXPECT_DEATH(
      {
        Eigen::internal::set_is_malloc_allowed(false);
        Eigen::MatrixXd m(50, 50);
        m.setZero();
      },
      "heap allocation is forbidden");
}

}  // namespace
}  // namespace foresight::mader
