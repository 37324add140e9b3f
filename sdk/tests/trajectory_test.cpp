#include "foresight/trajectory.hpp"

#include <gtest/gtest.h>

namespace foresight {
namespace {

// x(tau) = 1 + 2 tau + 3 tau^2 + 4 tau^3 on [0, 2], y = -tau^7, z = 5.
TrajectoryPiece cubic_piece(double start) {
  TrajectoryPiece p;
  p.start_time = start;
  p.duration = 2.0;
  p.position.row(0).head<4>() << 1, 2, 3, 4;
  p.position(1, 7) = -1.0;
  p.position(2, 0) = 5.0;
  return p;
}

TEST(Trajectory, EvaluatesPositionAndDerivativesInClosedForm) {
  const Trajectory t({cubic_piece(10.0)});
  const double tau = 0.5;
  const TrajectoryPoint p = t.at(10.0 + tau);
  EXPECT_DOUBLE_EQ(p.position.x(), 1 + 2 * tau + 3 * tau * tau + 4 * tau * tau * tau);
  EXPECT_DOUBLE_EQ(p.velocity.x(), 2 + 6 * tau + 12 * tau * tau);
  EXPECT_DOUBLE_EQ(p.acceleration.x(), 6 + 24 * tau);
  EXPECT_DOUBLE_EQ(p.jerk.x(), 24);
  EXPECT_DOUBLE_EQ(p.position.y(), -std::pow(tau, 7));
  EXPECT_DOUBLE_EQ(t.derivative(10.0 + tau, 4).y(), -7 * 6 * 5 * 4 * std::pow(tau, 3));
  EXPECT_DOUBLE_EQ(p.position.z(), 5.0);
}

TEST(Trajectory, HoldsEndPointsAtRestOutsideItsSpan) {
  const Trajectory t({cubic_piece(0.0)});
  EXPECT_DOUBLE_EQ(t.position(-1.0).x(), 1.0);
  EXPECT_DOUBLE_EQ(t.position(5.0).x(), 1 + 4 + 12 + 32);
  EXPECT_EQ(t.derivative(5.0, 1), Vec3::Zero());
  EXPECT_EQ(t.derivative(-1.0, 2), Vec3::Zero());
}

TEST(Trajectory, RejectsGapsBetweenPieces) {
  EXPECT_THROW(Trajectory({cubic_piece(0.0), cubic_piece(2.5)}), std::invalid_argument);
  EXPECT_NO_THROW(Trajectory({cubic_piece(0.0), cubic_piece(2.0)}));
  EXPECT_THROW(Trajectory(std::vector<TrajectoryPiece>{}), std::invalid_argument);
}

TEST(Trajectory, SpliceCutsThePieceAndAppendsTheTail) {
  const Trajectory base({cubic_piece(0.0), cubic_piece(2.0)});
  const Trajectory tail = Trajectory::hold(1.5, base.position(1.5));
  const Trajectory spliced = base.spliced(1.5, tail);
  ASSERT_EQ(spliced.pieces().size(), 2u);
  EXPECT_DOUBLE_EQ(spliced.pieces()[0].duration, 1.5);
  EXPECT_DOUBLE_EQ(spliced.end_time(), 1.5);
  EXPECT_EQ(spliced.position(1.0), base.position(1.0));
  EXPECT_EQ(spliced.position(3.0), base.position(1.5));
  EXPECT_THROW(base.spliced(1.0, tail), std::invalid_argument);
}

TEST(Trajectory, SpliceAfterTheEndMakesTheRestExplicit) {
  const Trajectory base({cubic_piece(0.0)});
  const Trajectory tail = Trajectory::hold(3.0, base.position(2.0));
  const Trajectory spliced = base.spliced(3.0, tail);
  ASSERT_EQ(spliced.pieces().size(), 3u);
  EXPECT_DOUBLE_EQ(spliced.pieces()[1].start_time, 2.0);
  EXPECT_DOUBLE_EQ(spliced.pieces()[1].duration, 1.0);
  EXPECT_EQ(spliced.position(2.5), base.position(2.0));
  EXPECT_EQ(spliced.largest_jump(0), 0.0);
}

TEST(Trajectory, SpliceBeforeTheStartReplacesEverything) {
  const Trajectory base({cubic_piece(5.0)});
  const Trajectory tail = Trajectory::hold(1.0, Vec3::Zero());
  EXPECT_EQ(base.spliced(1.0, tail).pieces().size(), 1u);
}

TEST(Trajectory, MeasuresJumpsAtJoins) {
  const Trajectory continuous_in_time({cubic_piece(0.0), cubic_piece(2.0)});
  // At the join x jumps from 49 back to 1 and y from -2^7 back to 0; the larger is y's.
  EXPECT_DOUBLE_EQ(continuous_in_time.largest_jump(0), 128.0);
  // Velocity: x' goes from 2 + 12 + 48 = 62 to 2, y' from -7 * 2^6 = -448 to 0.
  EXPECT_DOUBLE_EQ(continuous_in_time.largest_jump(1), 448.0);
}

TEST(Trajectory, AfterStartsExactlyAtTheGivenTimeWithTheSameMotion) {
  const Trajectory t({cubic_piece(0.0), cubic_piece(2.0)});
  const Trajectory tail = t.after(1.25);
  EXPECT_DOUBLE_EQ(tail.start_time(), 1.25);
  EXPECT_DOUBLE_EQ(tail.end_time(), 4.0);
  ASSERT_EQ(tail.pieces().size(), 2u);
  for (double time = 1.25; time <= 4.0; time += 0.0625)
    for (int order = 0; order <= 7; ++order)
      EXPECT_NEAR((tail.derivative(time, order) - t.derivative(time, order)).norm(), 0.0,
                  1e-9 * (1.0 + t.derivative(time, order).norm()))
          << "t = " << time << ", derivative " << order;
  const Trajectory ended = t.after(9.0);
  EXPECT_DOUBLE_EQ(ended.start_time(), 9.0);
  EXPECT_EQ(ended.position(9.0), t.position(4.0));
}

TEST(Trajectory, WithoutPastKeepsTheCurrentPiece) {
  const Trajectory t({cubic_piece(0.0), cubic_piece(2.0), cubic_piece(4.0)});
  const Trajectory trimmed = t.without_past(3.0);
  ASSERT_EQ(trimmed.pieces().size(), 2u);
  EXPECT_DOUBLE_EQ(trimmed.start_time(), 2.0);
  EXPECT_EQ(t.without_past(100.0).pieces().size(), 1u);
}

}  // namespace
}  // namespace foresight
