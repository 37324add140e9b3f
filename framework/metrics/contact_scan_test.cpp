#include "metrics/contact_scan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace foresight::detail {
namespace {

// A point moving along x at `speed` with lateral offset `y`, relative to a box at the origin.
RelativeMotion straight_pass(double x0, double speed, double y) {
  return [=](double t) { return RelativeState{Vec3(x0 + speed * t, y, 0.0), Vec3(speed, 0, 0)}; };
}

TEST(ContactScan, ConstantVelocityPassGivesTheClosedFormContactInterval) {
  // Box half 0.15, radius 0.15, lateral offset 0.25: the rounded box reaches
  // |x| <= 0.15 + sqrt(0.15^2 - 0.1^2) along the path.
  const double reach = 0.15 + std::sqrt(0.15 * 0.15 - 0.1 * 0.1);
  const double x0 = -1.0;
  const double speed = 4.0;
  std::vector<TimeInterval> contacts;
  double min_separation = std::numeric_limits<double>::infinity();
  double min_clearance = std::numeric_limits<double>::infinity();
  scan_contacts(straight_pass(x0, speed, 0.25), {Vec3::Constant(0.15), 0.15}, 0.0, 0.5,
                {&min_separation, &min_clearance}, contacts);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_NEAR(contacts[0].begin, (-reach - x0) / speed, 1e-8);
  EXPECT_NEAR(contacts[0].end, (reach - x0) / speed, 1e-8);
  EXPECT_NEAR(min_separation, 0.25, kRelativeMotionTolerance);
  EXPECT_NEAR(min_clearance, 0.1 - 0.15, kRelativeMotionTolerance);
}

TEST(ContactScan, MissWithEndPointsFarApartFindsTheClosestApproach) {
  std::vector<TimeInterval> contacts;
  double min_separation = std::numeric_limits<double>::infinity();
  scan_contacts(straight_pass(-3.0, 10.0, 0.7), {Vec3::Constant(0.15), 0.15}, 0.0, 0.6,
                {&min_separation, nullptr}, contacts);
  EXPECT_TRUE(contacts.empty());
  EXPECT_NEAR(min_separation, 0.7, kRelativeMotionTolerance);
}

TEST(ContactScan, ContactAlreadyUnderwayStartsAtTheIntervalStart) {
  std::vector<TimeInterval> contacts;
  scan_contacts(straight_pass(0.0, 0.0, 0.0), {Vec3::Constant(0.15), 0.15}, 2.0, 3.0, {}, contacts);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].begin, 2.0);
  EXPECT_EQ(contacts[0].end, 3.0);
}

TEST(ContactScan, ZeroLengthIntervalIsOnePoint) {
  std::vector<TimeInterval> contacts;
  scan_contacts(straight_pass(0.0, 1.0, 0.0), {Vec3::Zero(), 0.1}, 0.0, 0.0, {}, contacts);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].end - contacts[0].begin, 0.0);
}

TEST(ContactScan, TeleportingBodyTerminates) {
  // A jump in position keeps the chord speed unbounded; halving must still stop.
  const RelativeMotion jump = [](double t) {
    return RelativeState{Vec3(t < 0.5 ? -1.0 : 1.0, 0, 0), Vec3::Zero()};
  };
  std::vector<TimeInterval> contacts;
  scan_contacts(jump, {Vec3::Zero(), 0.1}, 0.0, 1.0, {}, contacts);
  EXPECT_TRUE(contacts.empty());
}

TEST(ContactScan, RefinementIsBoundedWhateverTheSpeed) {
  // Grazing contact at every instant with a relative speed of 1e11 m/s: every sub-interval is
  // undecided, and halving down to kShortestSubinterval alone would take 2^23 samples of this
  // 0.01 s interval (a layout speed of 1e200 m/s never finished a run).
  int calls = 0;
  const RelativeMotion buzzing = [&calls](double t) {
    ++calls;
    return RelativeState{Vec3(0.1 * std::sin(1e12 * t), 0, 0),
                         Vec3(1e11 * std::cos(1e12 * t), 0, 0)};
  };
  std::vector<TimeInterval> contacts;
  scan_contacts(buzzing, {Vec3::Zero(), 0.1}, 0.0, 0.01, {}, contacts);
  // 2^14 leaves, each with at most one bisection of about log2(0.01 / 2^14 / 1e-9) steps.
  EXPECT_LE(calls, (1 << kMaxRefinementDepth) * 12);
  EXPECT_FALSE(contacts.empty());
}

TEST(ContactScan, NonFiniteMotionIsAnError) {
  const RelativeMotion broken = [](double t) {
    return RelativeState{Vec3(t > 0.3 ? std::nan("") : 1.0, 0, 0), Vec3::Zero()};
  };
  std::vector<TimeInterval> contacts;
  EXPECT_THROW(scan_contacts(broken, {Vec3::Zero(), 0.1}, 0.0, 1.0, {}, contacts),
               std::invalid_argument);
}

TEST(ContactScan, UnionLengthCountsOverlapsOnce) {
  EXPECT_DOUBLE_EQ(union_length({{0.0, 1.0}, {0.5, 2.0}, {3.0, 3.5}, {3.1, 3.2}}), 2.5);
  EXPECT_DOUBLE_EQ(union_length({}), 0.0);
}

TEST(ContactScan, NewContactsSkipOnlyAContinuedOne) {
  const std::vector<TimeInterval> contacts{{1.0, 1.2}, {1.5, 2.0}};
  EXPECT_EQ(new_contacts(contacts, 1.0, true), 1);
  EXPECT_EQ(new_contacts(contacts, 1.0, false), 2);
  EXPECT_EQ(new_contacts(contacts, 0.9, true), 2) << "not touching at t0: a new contact";
  EXPECT_EQ(new_contacts({}, 1.0, true), 0);
}

TEST(MotionReach, IsTheScansBoundOnOneBodysMotion) {
  // 1.5 x 0.1 s x the largest of 2 m/s, 3 m/s and the chord's 0.5 m / 0.1 s = 5 m/s.
  EXPECT_DOUBLE_EQ(motion_reach(Vec3::Zero(), Vec3(2, 0, 0), Vec3(0, 0.5, 0), Vec3(0, 3, 0), 0.1),
                   1.5 * 0.1 * 5.0);
  EXPECT_DOUBLE_EQ(motion_reach(Vec3::Zero(), Vec3(2, 0, 0), Vec3(0.1, 0, 0), Vec3(3, 0, 0), 0.1),
                   1.5 * 0.1 * 3.0);
  EXPECT_EQ(motion_reach(Vec3::Zero(), Vec3(2, 0, 0), Vec3::Zero(), Vec3(2, 0, 0), 0.0), 0.0);
}

}  // namespace
}  // namespace foresight::detail
