#include "search/sampling_window.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "spline/spline_basis.hpp"

namespace foresight::mader::detail {
namespace {

TEST(ClampedKnots, SpansShrinkNearTheClampedEnds) {
  const ClampedKnots knots{4, 0.5};
  const double expected_knots[] = {0, 0, 0, 0, 0.5, 1.0, 1.5, 2, 2, 2, 2};
  for (int m = 0; m < 11; ++m) EXPECT_DOUBLE_EQ(knots.at(m), expected_knots[m]) << "knot " << m;
  const double position_spans[] = {0.5, 1.0, 1.5, 1.5, 1.0, 0.5};
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(knots.position_span(i), position_spans[i]) << i;
  const double velocity_spans[] = {0.5, 1.0, 1.0, 1.0, 0.5};
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(knots.velocity_span(i), velocity_spans[i]) << i;
  EXPECT_EQ(knots.last_free_index(), 4);
}

TEST(VelocityWindow, InteriorLevelInClosedForm) {
  // num_pol 6, i = 2: s = t_5 - t_3 = 2 dt = 1, j_max dt = 3; a_{i-1} in
  // [max(-4, a - 3), min(4, a + 3)] and v = v_prev + s / 2 * a_{i-1}.
  KinematicLimits limits;
  limits.v_max = Vec3::Constant(10.0);
  limits.a_max = Vec3::Constant(4.0);
  limits.j_max = Vec3::Constant(6.0);
  const VelocityWindow window =
      velocity_window({6, 0.5}, 2, Vec3(1, 0, -1), Vec3(0, 2, 0), limits, 1.0);
  EXPECT_TRUE((window.lo - Vec3(-0.5, -0.5, -2.5)).isZero(1e-12)) << window.lo.transpose();
  EXPECT_TRUE((window.hi - Vec3(2.5, 2.0, 0.5)).isZero(1e-12)) << window.hi.transpose();
  EXPECT_FALSE(window.empty());
}

TEST(VelocityWindow, VelocityLimitAndShrink) {
  KinematicLimits limits;
  limits.v_max = Vec3::Constant(10.0);
  limits.a_max = Vec3::Constant(4.0);
  limits.j_max = Vec3::Constant(6.0);
  const VelocityWindow full =
      velocity_window({6, 0.5}, 2, Vec3(9.5, 0, 0), Vec3::Zero(), limits, 1.0);
  EXPECT_DOUBLE_EQ(full.hi.x(), 10.0);
  EXPECT_DOUBLE_EQ(full.lo.x(), 8.0);
  const VelocityWindow shrunk =
      velocity_window({6, 0.5}, 2, Vec3(9.5, 0, 0), Vec3::Zero(), limits, 0.5);
  EXPECT_DOUBLE_EQ(shrunk.lo.x(), 8.5);
  EXPECT_DOUBLE_EQ(shrunk.hi.x(), 9.5);
}

TEST(VelocityWindow, EmptyWhenTheAccelerationIsAlreadyOutOfReach) {
  KinematicLimits limits;
  limits.a_max = Vec3::Constant(4.0);
  limits.j_max = Vec3::Constant(6.0);
  // a_{i-2} = 8 > a_max + j_max dt = 7: no a_{i-1} within a_max is one jerk step away.
  EXPECT_TRUE(velocity_window({6, 0.5}, 2, Vec3::Zero(), Vec3(8, 0, 0), limits, 1.0).empty());
}

// Independent check through SplineBasis (Cox-de Boor matrices): put v_i at a window edge on one
// axis, build the control points (and the stop, at the last level) and measure every limit the
// window stands for. At the edge the tightest one is met exactly; a little beyond, one is broken.
class WindowEdges : public ::testing::TestWithParam<int> {};

struct WindowCase {
  int num_pol = 0;
  int i = 0;
  double dt = 0.4;
  KinematicLimits limits;
  planners::ControlPoints prefix;  // q_0 .. q_i
};

WindowCase make_case(int num_pol, int i) {
  WindowCase s;
  s.num_pol = num_pol;
  s.i = i;
  s.limits.v_max = Vec3(3.0, 2.5, 2.0);
  s.limits.a_max = Vec3(6.0, 5.0, 4.0);
  s.limits.j_max = Vec3(20.0, 15.0, 25.0);
  s.prefix.resize(3, i + 1);
  const std::array<Vec3, 3> q = planners::initial_control_points(Vec3::Zero(), Vec3(1.0, -0.5, 0.3),
                                                                 Vec3(0.5, 1.0, -0.8), s.dt);
  for (int k = 0; k < 3; ++k) s.prefix.col(k) = q[static_cast<std::size_t>(k)];
  for (int k = 3; k <= i; ++k) s.prefix.col(k) = s.prefix.col(k - 1) + Vec3(0.5, 0.1, -0.05);
  return s;
}

/// min over the window's constraints of (limit - |value|) / limit along `axis`, with v_i = v.
double smallest_margin(const WindowCase& s, const Vec3& v, int axis) {
  const planners::SplineBasis basis(s.num_pol);
  const ClampedKnots knots{s.num_pol, s.dt};
  const bool stop = s.i + 1 == knots.last_free_index();
  planners::ControlPoints q(3, s.num_pol + 3);
  q.leftCols(s.i + 1) = s.prefix;
  q.col(s.i + 1) = s.prefix.col(s.i) + knots.position_span(s.i) * v / 3.0;
  for (int k = s.i + 2; k < q.cols(); ++k) q.col(k) = stop ? q.col(s.i + 1) : q.col(k - 1);
  double margin = (s.limits.v_max[axis] - std::abs(v[axis])) / s.limits.v_max[axis];
  const int last_segment = stop ? s.i : s.i - 2;
  for (int j = s.i - 2; j <= last_segment; ++j) {
    const Eigen::Matrix<double, 3, 4> window = q.middleCols<4>(j);
    const Eigen::Matrix<double, 3, 2> a = window * basis.acceleration_ends(j) / (s.dt * s.dt);
    const Vec3 jerk = window * basis.jerk(j) / (s.dt * s.dt * s.dt);
    // Segment i - 2's first end, a_{i-2}, is fixed by the prefix: not the window's business.
    for (int end = j == s.i - 2 ? 1 : 0; end < 2; ++end) {
      margin =
          std::min(margin, (s.limits.a_max[axis] - std::abs(a(axis, end))) / s.limits.a_max[axis]);
    }
    margin = std::min(margin, (s.limits.j_max[axis] - std::abs(jerk[axis])) / s.limits.j_max[axis]);
  }
  return margin;
}

TEST_P(WindowEdges, EdgesAreExactlyTight) {
  const int num_pol = GetParam() / 10;
  const int i = GetParam() % 10;
  const WindowCase s = make_case(num_pol, i);
  const ClampedKnots knots{num_pol, s.dt};
  const Vec3 v_previous =
      3.0 * (s.prefix.col(i) - s.prefix.col(i - 1)) / knots.position_span(i - 1);
  const Vec3 v_before =
      3.0 * (s.prefix.col(i - 1) - s.prefix.col(i - 2)) / knots.position_span(i - 2);
  const Vec3 a_previous = 2.0 * (v_previous - v_before) / knots.velocity_span(i - 2);
  const VelocityWindow window = velocity_window(knots, i, v_previous, a_previous, s.limits, 1.0);
  ASSERT_FALSE(window.empty()) << window.lo.transpose() << " / " << window.hi.transpose();
  const Vec3 centre = 0.5 * (window.lo + window.hi);
  for (int axis = 0; axis < 3; ++axis) {
    for (int edge = 0; edge < 2; ++edge) {
      Vec3 v = centre;
      v[axis] = edge == 0 ? window.lo[axis] : window.hi[axis];
      EXPECT_NEAR(smallest_margin(s, v, axis), 0.0, 1e-9) << "axis " << axis << " edge " << edge;
      v[axis] += edge == 0 ? -1e-3 : 1e-3;
      EXPECT_LT(smallest_margin(s, v, axis), -1e-6) << "axis " << axis << " edge " << edge;
    }
    EXPECT_GT(smallest_margin(s, centre, axis), 0.0) << "axis " << axis;
  }
}

// num_pol * 10 + i: interior levels, and the last level (i = num_pol - 1) with its stop.
INSTANTIATE_TEST_SUITE_P(Levels, WindowEdges, ::testing::Values(62, 63, 64, 43, 32, 53));

}  // namespace
}  // namespace foresight::mader::detail
