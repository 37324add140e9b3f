#include "foresight/commit_check.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace foresight {
namespace {

using ::testing::HasSubstr;

// x(t) = v t on [0, 2] then at rest would be discontinuous in velocity; build pieces by hand.
TrajectoryPiece piece(double start, double duration, std::initializer_list<double> x) {
  TrajectoryPiece p;
  p.start_time = start;
  p.duration = duration;
  int k = 0;
  for (const double c : x) p.position(0, k++) = c;
  return p;
}

// The rest-to-rest minimum-jerk shape from x = 0 to x = 1 over 1 s: 10 t^3 - 15 t^4 + 6 t^5.
Trajectory min_jerk(double start) { return Trajectory({piece(start, 1.0, {0, 0, 0, 10, -15, 6})}); }

TEST(CommitCheck, AcceptsAContinuousCandidateThatEndsAtRest) {
  const Trajectory committed = Trajectory::hold(0.0, Vec3::Zero());
  EXPECT_EQ(commit_refusal(committed, min_jerk(0.5), 0.5), "");
}

TEST(CommitCheck, RefusesALateCandidate) {
  const Trajectory committed = Trajectory::hold(0.0, Vec3::Zero());
  EXPECT_THAT(commit_refusal(committed, min_jerk(0.3), 0.5), HasSubstr("late"));
}

TEST(CommitCheck, RefusesAPositionJumpAtTheStart) {
  const Trajectory committed = Trajectory::hold(0.0, Vec3(0.01, 0, 0));
  EXPECT_THAT(commit_refusal(committed, min_jerk(0.5), 0.5),
              HasSubstr("position at the candidate's start jumps"));
}

TEST(CommitCheck, RefusesAVelocityJumpAtTheStart) {
  // Committed: moving at 1 m/s along x through the splice time.
  const Trajectory committed({piece(0.0, 10.0, {0, 1})});
  const Trajectory candidate = Trajectory::hold(0.5, Vec3(0.5, 0, 0));
  EXPECT_THAT(commit_refusal(committed, candidate, 0.5),
              HasSubstr("velocity at the candidate's start jumps by 1"));
}

TEST(CommitCheck, RefusesACandidateThatDoesNotEndAtRest) {
  const Trajectory committed = Trajectory::hold(0.0, Vec3::Zero());
  // Starts at rest (x = t^3 has zero velocity and acceleration at 0) but ends moving.
  const Trajectory candidate({piece(0.5, 1.0, {0, 0, 0, 1})});
  EXPECT_THAT(commit_refusal(committed, candidate, 0.5), HasSubstr("does not end at rest"));
}

TEST(CommitCheck, RefusesAJumpBetweenTheCandidatesPieces) {
  const Trajectory committed = Trajectory::hold(0.0, Vec3::Zero());
  const Trajectory candidate({piece(0.5, 1.0, {0}), piece(1.5, 1.0, {0.2})});
  EXPECT_THAT(commit_refusal(committed, candidate, 0.5),
              HasSubstr("between the candidate's pieces"));
}

}  // namespace
}  // namespace foresight
