// The upload path: pieces from a flown trajectory, the uav_trajectory CSV (read back by the
// independent reader of crazyswarm_test_support.hpp), continuity, piece counts, memory segmenting.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "crazyswarm_test_support.hpp"
#include "uav_trajectory_csv.hpp"
#include "upload_pieces.hpp"
#include "upload_plan.hpp"

namespace foresight::crazyswarm {
namespace {

using testing::Cubic;
using testing::cubic_in_pieces;
using ::testing::HasSubstr;
using testing::read_uav_trajectory_csv;

/// The flight as the host splices it: a hold at the start from t = 0, then a plan from t = 0.05.
Trajectory spliced_flight(const Trajectory& plan) {
  return Trajectory::hold(0.0, plan.position(plan.start_time())).spliced(plan.start_time(), plan);
}

TEST(UploadPieces, TheCsvReadBackIsTheFlownMotionInDegree7Pieces) {
  const Cubic cubic = Cubic::from_rest(0.05);
  const Trajectory plan = cubic_in_pieces(cubic, 0.05, 6, 0.4);
  const Trajectory flown = spliced_flight(plan);
  const UploadPieces pieces = upload_pieces(flown);
  ASSERT_TRUE(pieces.error.empty()) << pieces.error;
  // The zero-length hold at t = 0 is dropped, the rest until 0.05 s is a piece of its own.
  EXPECT_DOUBLE_EQ(pieces.start_time, 0.0);
  ASSERT_EQ(pieces.pieces.size(), 7u);

  const testing::CsvFile csv =
      read_uav_trajectory_csv(uav_trajectory_csv(pieces.pieces, 0, pieces.pieces.size()));
  EXPECT_EQ(csv.header.rfind("duration,x^0,", 0), 0u)
      << "a header line comes first: loadcsv skips line 1";
  ASSERT_EQ(csv.pieces.size(), 7u);
  for (std::size_t columns : csv.columns)
    EXPECT_EQ(columns, 33u) << "duration and 8 coefficients for 4 axes";
  EXPECT_NEAR(csv.duration(), 0.05 + 6 * 0.4, 1e-12);
  // The CSV's time restarts at 0 in each piece; t_csv = t_run - start_time.
  for (double t = 0.0; t <= csv.duration(); t += 0.013) {
    const double run_time = t + pieces.start_time;
    const Vec3 expected = run_time < 0.05 ? cubic.position(0.05) : cubic.position(run_time);
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_NEAR(csv.value(t, axis, 0), expected(axis), 1e-9) << "t " << t;
    if (run_time >= 0.05) {
      EXPECT_NEAR(csv.value(t, 0, 1), cubic.velocity(run_time).x(), 1e-9);
      EXPECT_NEAR(csv.value(t, 1, 2), cubic.acceleration(run_time).y(), 1e-9);
    }
  }
}

TEST(UploadPieces, JumpsWithinTheHostsCommitToleranceAreBlendedAwayInsideTheLaterPiece) {
  const Cubic cubic;
  std::vector<TrajectoryPiece> pieces = cubic_in_pieces(cubic, 0.0, 3, 0.5).pieces();
  // What the host accepts at a commit: 1e-6 m, 1e-6 m/s, 1e-5 m/s^2.
  pieces[1].position(0, 0) += 8e-7;
  pieces[1].position(1, 1) -= 9e-7;
  pieces[2].position(2, 2) += 4e-6;
  const Trajectory flown(pieces);
  ASSERT_GT(flown.largest_jump(0), 7e-7);
  const UploadPieces upload = upload_pieces(flown);
  ASSERT_TRUE(upload.error.empty());
  for (int order = 0; order <= 2; ++order)
    EXPECT_LE(largest_join_jump(upload.pieces, order), kJoinTolerance) << "derivative " << order;
  // The blend moves the motion by about the jump, never more than a few times it.
  for (double t = 0.0; t < 1.5; t += 0.01) {
    const auto index = static_cast<std::size_t>(std::min(2.0, std::floor(t / 0.5)));
    const double tau = t - 0.5 * static_cast<double>(index);
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_NEAR(evaluate(upload.pieces[index], axis, tau, 0), flown.position(t)(axis), 5e-6)
          << "t " << t;
  }
  // And vanishes at the end of the blended piece with its first three derivatives.
  for (int order = 0; order <= 3; ++order)
    EXPECT_NEAR(evaluate(upload.pieces[1], 0, 0.5, order),
                detail::polynomial_derivative(pieces[1].position.row(0), 0.5, order), 1e-9);
}

TEST(UploadPieces, AOnePieceFlightBecomesTwoHalvesOfTheSamePolynomial) {
  const Cubic cubic;
  const Trajectory flown = cubic_in_pieces(cubic, 1.0, 1, 2.0);
  const UploadPieces upload = upload_pieces(flown);
  ASSERT_EQ(upload.pieces.size(), 2u) << "Crazyswarm's loadcsv fails on a one-row CSV";
  EXPECT_DOUBLE_EQ(upload.pieces[0].duration, 1.0);
  EXPECT_DOUBLE_EQ(upload.pieces[1].duration, 1.0);
  for (double tau = 0.0; tau <= 1.0; tau += 0.1)
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_NEAR(evaluate(upload.pieces[1], axis, tau, 0), cubic.position(2.0 + tau)(axis), 1e-12);
}

TEST(UploadPieces, ShortPiecesAreMergedIntoThePreviousOne) {
  const Cubic cubic;
  std::vector<TrajectoryPiece> pieces = cubic_in_pieces(cubic, 0.0, 3, 0.5).pieces();
  pieces[1].duration = 0.5 - 3e-5;
  TrajectoryPiece sliver = cubic_in_pieces(cubic, 1.0 - 3e-5, 1, 3e-5).pieces().front();
  pieces.insert(pieces.begin() + 2, sliver);
  const UploadPieces upload = upload_pieces(Trajectory(pieces));
  ASSERT_EQ(upload.pieces.size(), 3u);
  EXPECT_NEAR(upload.pieces[1].duration, 0.5, 1e-12);
  EXPECT_LE(largest_join_jump(upload.pieces, 0), kJoinTolerance);
}

TEST(UploadPieces, AJumpTheHostWouldNotCommitIsRefusedNotBlended) {
  const Cubic cubic;  // moving at t = 0.05: spliced after a hold, a velocity jump
  const UploadPieces upload = upload_pieces(spliced_flight(cubic_in_pieces(cubic, 0.05, 2, 0.5)));
  EXPECT_TRUE(upload.pieces.empty());
  // v_x(0.05) = 0.4 + 2 (-0.03) 0.05 + 3 (0.001) 0.05^2 = 0.3970075 m/s
  EXPECT_THAT(upload.error, HasSubstr("velocity jumps by 0.397 m/s on axis x at t = 0.050 s"));
}

TEST(UploadPieces, AFlightWithoutACommittedPlanHasNothingToUpload) {
  const UploadPieces upload = upload_pieces(Trajectory::hold(0.0, Vec3(1, 2, 0)));
  EXPECT_TRUE(upload.pieces.empty());
  EXPECT_THAT(upload.error, HasSubstr("no plan was committed"));
}

std::vector<UploadPiece> pieces_of(int count) {
  const UploadPieces upload = upload_pieces(cubic_in_pieces(Cubic(), 0.0, count, 0.25));
  EXPECT_EQ(upload.pieces.size(), static_cast<std::size_t>(count));
  return upload.pieces;
}

TEST(UploadPlan, AFlightThatFitsIsOneTrajectoryAtIdZeroOffsetZero) {
  const UploadPlan plan = plan_upload(pieces_of(31), 0.0, FirmwareLimits{});
  ASSERT_TRUE(plan.error.empty()) << plan.error;
  ASSERT_EQ(plan.segments.size(), 1u);
  EXPECT_FALSE(plan.double_buffered);
  EXPECT_EQ(plan.segments[0].trajectory_id, 0);
  EXPECT_EQ(plan.segments[0].piece_offset, 0);
  EXPECT_EQ(plan.segments[0].bytes(), 31 * 132);
  EXPECT_LE(plan.segments[0].bytes(), 4096);
  EXPECT_NEAR(plan.segments[0].duration, 31 * 0.25, 1e-12);
}

TEST(UploadPlan, ALongerFlightAlternatesBetweenTheMemorysHalves) {
  const FirmwareLimits limits;                            // 31 pieces: halves of 15
  const std::vector<UploadPiece> pieces = pieces_of(46);  // 15 + 15 + 15 + 1 -> 15 + 15 + 14 + 2
  const UploadPlan plan = plan_upload(pieces, 2.0, limits);
  ASSERT_TRUE(plan.error.empty()) << plan.error;
  EXPECT_TRUE(plan.double_buffered);
  ASSERT_EQ(plan.segments.size(), 4u);
  const std::size_t expected_counts[] = {15, 15, 14, 2};
  std::size_t next_piece = 0;
  double next_start = 2.0;
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const UploadSegment& segment = plan.segments[k];
    SCOPED_TRACE(k);
    EXPECT_EQ(segment.piece_count, expected_counts[k]);
    EXPECT_EQ(segment.trajectory_id, static_cast<std::int64_t>(k % 2));
    EXPECT_LT(segment.trajectory_id, limits.trajectory_ids);
    EXPECT_EQ(segment.piece_offset, static_cast<std::int64_t>(k % 2) * 15)
        << "offsets are piece indices";
    // The two halves never overlap, and both fit in memory together.
    EXPECT_LE((segment.piece_offset + 15) * kRawPieceBytes, limits.memory_bytes);
    EXPECT_EQ(segment.first_piece, next_piece);
    EXPECT_NEAR(segment.start_time, next_start, 1e-12);
    next_piece += segment.piece_count;
    next_start += segment.duration;
  }
  EXPECT_EQ(next_piece, pieces.size());
}

TEST(UploadPlan, EachHandoverStoresTheNextSegmentsPathForTheContinuationWithinItsHalf) {
  const std::vector<UploadPiece> pieces = pieces_of(40);  // 0.25 s each
  const UploadPlan plan = plan_upload(pieces, 1.0, FirmwareLimits{}, 0.3);
  ASSERT_TRUE(plan.error.empty()) << plan.error;
  // Halves of 15: 13 pieces and 2 of continuation (0.25 s and 0.05 s of the next piece), twice,
  // then the last 14 without a continuation.
  ASSERT_EQ(plan.segments.size(), 3u);
  std::size_t own = 0;
  for (std::size_t k = 0; k < plan.segments.size(); ++k) {
    const UploadSegment& segment = plan.segments[k];
    SCOPED_TRACE(k);
    EXPECT_LE(segment.stored_pieces(), 15u);
    EXPECT_EQ(segment.bytes(), static_cast<std::int64_t>(segment.stored_pieces()) * 132);
    const std::vector<UploadPiece> stored = stored_pieces(pieces, segment);
    ASSERT_EQ(stored.size(), segment.stored_pieces());
    double total = 0.0;
    for (const UploadPiece& piece : stored) total += piece.duration;
    const bool last = k + 1 == plan.segments.size();
    EXPECT_NEAR(segment.continuation, last ? 0.0 : 0.3, 1e-12);
    EXPECT_NEAR(total, segment.duration + segment.continuation, 1e-12);
    if (!last) {
      EXPECT_EQ(segment.continuation_pieces, 2u);
      EXPECT_NEAR(stored.back().duration, 0.05, 1e-12) << "the last one cut at 0.3 s";
      // The continuation is the next segment's first pieces, polynomial for polynomial.
      EXPECT_EQ(stored[segment.piece_count].coefficients,
                pieces[plan.segments[k + 1].first_piece].coefficients);
    }
    own += segment.piece_count;
  }
  EXPECT_EQ(own, pieces.size());
  FirmwareLimits small;
  small.max_pieces = 7;  // halves of 3: a segment of 2 and 2 pieces of continuation do not fit
  EXPECT_THAT(plan_upload(pieces_of(8), 0.0, small, 0.3).error,
              HasSubstr("cannot hold a segment of 2 pieces and the 0.3 s continuation"));
}

TEST(UploadPlan, TheMemoryByteLimitBindsBeforeThePieceLimit) {
  FirmwareLimits limits;
  limits.memory_bytes = 1000;  // 7 pieces of 132 bytes
  EXPECT_EQ(limits.piece_capacity(), 7);
  EXPECT_EQ(plan_upload(pieces_of(7), 0.0, limits).segments.size(), 1u);
  const UploadPlan plan = plan_upload(pieces_of(8), 0.0, limits);
  ASSERT_TRUE(plan.error.empty()) << plan.error;
  ASSERT_EQ(plan.segments.size(), 3u);  // halves of 3: 3 + 3 + 2
  for (const UploadSegment& segment : plan.segments)
    EXPECT_LE(segment.piece_offset * 132 + segment.bytes(), 1000);
}

TEST(UploadPlan, LimitsThatCannotHoldTheFlightAreAClearError) {
  FirmwareLimits tiny;
  tiny.max_pieces = 5;
  const UploadPlan halves = plan_upload(pieces_of(6), 0.0, tiny);
  EXPECT_TRUE(halves.segments.empty());
  EXPECT_THAT(halves.error, HasSubstr("two halves of at least 3 pieces"));
  FirmwareLimits one;
  one.memory_bytes = 200;
  EXPECT_THAT(plan_upload(pieces_of(2), 0.0, one).error, HasSubstr("hold 1 pieces"));
  FirmwareLimits single_id;
  single_id.trajectory_ids = 1;
  EXPECT_TRUE(plan_upload(pieces_of(31), 0.0, single_id).error.empty());
  EXPECT_THAT(plan_upload(pieces_of(32), 0.0, single_id).error, HasSubstr("trajectory_ids 1"));
}

}  // namespace
}  // namespace foresight::crazyswarm
