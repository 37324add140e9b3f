#include "separation/hull_cores.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "separation/interval_hulls.hpp"
#include "separation/separator.hpp"

namespace foresight::mader {
namespace {

using Own = Eigen::Matrix<double, 3, 4>;

Eigen::Matrix3Xd boxes(const std::vector<Vec3>& centres, const Vec3& half) {
  Eigen::Matrix3Xd corners(3, 8 * static_cast<Eigen::Index>(centres.size()));
  Eigen::Index column = 0;
  for (const Vec3& centre : centres)
    for (int k = 0; k < 8; ++k)  // an order unlike interval_hulls': any order is a box
      corners.col(column++) =
          centre + Vec3((k & 4) ? half.x() : -half.x(), (k & 1) ? half.y() : -half.y(),
                        (k & 2) ? half.z() : -half.z());
  return corners;
}

/// A small tetrahedron around `at` (its centroid).
Own tetrahedron(const Vec3& at, double size = 0.1) {
  Own own;
  own << size, -size, -size, size,  //
      size, -size, size, -size,     //
      size, size, -size, -size;
  return own.colwise() + at;
}

TEST(HullCores, FindsTheBoxesOfTheReplannersHulls) {
  Forecast forecast;
  forecast.start_time = 0.0;
  forecast.step = 0.5;
  forecast.half_extent = Vec3(0.4, 0.4, 0.4);
  forecast.means = {Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(2, 0, 1)};
  forecast.covariances.assign(3, 0.01 * Mat3::Identity());
  HullCores cores;
  for (const Eigen::Matrix3Xd& hull : obstacle_hulls(forecast, {0.0, 0.5, 2}, 0.15))
    cores.add(hull);
  const AxisAlignedBox wall{Vec3(5, 5, 1), Vec3(0.1, 3, 1)};
  cores.add(static_box_hulls(wall, {0.0, 0.5, 1}, 0.15)[0]);
  ASSERT_EQ(cores.size(), 3u);
  EXPECT_EQ(cores.boxes(0), 2u) << "a constant velocity over the interval: its two end boxes";
  EXPECT_EQ(cores.boxes(1), 2u);
  EXPECT_EQ(cores.boxes(2), 1u);
}

TEST(HullCores, FindsNothingInAHullThatIsNotBoxes) {
  HullCores cores;
  cores.add(Eigen::Matrix3Xd(3, 0));
  Eigen::Matrix3Xd seven = boxes({Vec3::Zero()}, Vec3::Constant(1.0)).leftCols(7);
  cores.add(seven);
  Eigen::Matrix3Xd bent = boxes({Vec3::Zero()}, Vec3::Constant(1.0));
  bent(0, 3) += 0.5;  // one corner off the box
  cores.add(bent);
  Eigen::Matrix3Xd repeated(3, 8);
  repeated.colwise() = Vec3(1, 2, 3);  // all corners the same point: a box of size 0
  cores.add(repeated);
  ASSERT_EQ(cores.size(), 4u);
  for (std::size_t i = 0; i < cores.size(); ++i) {
    EXPECT_EQ(cores.boxes(i), 0u) << i;
    EXPECT_FALSE(cores.certainly_meets(i, tetrahedron(Vec3(1, 2, 3)))) << i;
  }
}

TEST(HullCores, CertifiesWhatLiesInsideAndNothingElse) {
  HullCores cores;
  cores.add(boxes({Vec3(0, 0, 0), Vec3(4, 0, 0)}, Vec3(1.0, 1.0, 1.0)));
  EXPECT_TRUE(cores.certainly_meets(0, tetrahedron(Vec3(0, 0, 0)))) << "in the first box";
  EXPECT_TRUE(cores.certainly_meets(0, tetrahedron(Vec3(2, 0.5, 0)))) << "swept between them";
  EXPECT_FALSE(cores.certainly_meets(0, tetrahedron(Vec3(2, 3, 0)))) << "beside the sweep";
  // A long thin tetrahedron through the first box with every vertex outside it: an edge crosses.
  Own through;
  through << -3, 3, 0, 0,  //
      0, 0.1, 3, -3,       //
      0, 0, 3, 3;
  EXPECT_TRUE(cores.certainly_meets(0, through));
  // A vertex inside by less than kMargin is left to the Separator.
  Own at_face = tetrahedron(Vec3(0, 0, 3), 0.1);
  at_face.col(0) = Vec3(0, 0, 1.0 - 0.5 * HullCores::kMargin);
  at_face.col(1) = Vec3(0.01, 0, 1.5);
  at_face.col(2) = Vec3(0, 0.01, 1.5);
  at_face.col(3) = Vec3(0.01, 0.01, 1.5);
  EXPECT_FALSE(cores.certainly_meets(0, at_face));
  at_face.col(0).z() = 1.0 - 2.0 * HullCores::kMargin;
  EXPECT_TRUE(cores.certainly_meets(0, at_face));

  EXPECT_TRUE(cores.box_inside(0, Vec3(3.5, -0.5, -0.5), Vec3(4.5, 0.5, 0.5)));
  EXPECT_FALSE(cores.box_inside(0, Vec3(1.5, -0.5, -0.5), Vec3(2.5, 0.5, 0.5)))
      << "only the core boxes count, not the sweep";
  EXPECT_FALSE(cores.box_inside(0, Vec3(3.5, -0.5, -0.5), Vec3(5.0, 0.5, 0.5)))
      << "touching a face is not inside";
}

TEST(HullCores, BoxesOfTwoSizesCountAtTheSmaller) {
  Eigen::Matrix3Xd two_sizes(3, 16);
  two_sizes << boxes({Vec3::Zero()}, Vec3(1, 1, 1)), boxes({Vec3(4, 0, 0)}, Vec3(1, 1, 2));
  HullCores cores;
  cores.add(two_sizes);
  EXPECT_EQ(cores.boxes(0), 2u);
  EXPECT_TRUE(cores.certainly_meets(0, tetrahedron(Vec3(2, 0, 0.5))));
  EXPECT_FALSE(cores.certainly_meets(0, tetrahedron(Vec3(4, 0, 1.5))))
      << "in the larger box, beyond the smaller size: left to the Separator";
  EXPECT_TRUE(cores.box_inside(0, Vec3(3.5, -0.5, -0.5), Vec3(4.5, 0.5, 0.5)));
}

// The certificates are never wrong: whatever they certify, the Separator finds no plane for.
TEST(HullCores, NeverCertifiesWhatTheSeparatorSeparates) {
  std::mt19937_64 random(20261221);
  std::uniform_real_distribution<double> place(-3.0, 3.0);
  std::uniform_real_distribution<double> size(0.05, 1.5);
  Separator separator;
  int certified = 0;
  int boxed = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    std::vector<Vec3> centres(1 + trial % 3);
    for (Vec3& c : centres) c = Vec3(place(random), place(random), place(random));
    const Eigen::Matrix3Xd hull = boxes(centres, Vec3(size(random), size(random), size(random)));
    HullCores cores;
    cores.add(hull);
    Own own;
    const Vec3 at = centres[0] + Vec3(place(random), place(random), place(random)) / 1.5;
    for (int v = 0; v < 4; ++v)
      own.col(v) = at + 0.6 * Vec3(place(random), place(random), place(random)) / 3.0;
    if (cores.certainly_meets(0, own)) {
      ++certified;
      EXPECT_FALSE(separator.separate(hull, own).has_value()) << "trial " << trial;
    }
    const Vec3 lo = own.rowwise().minCoeff();
    const Vec3 hi = own.rowwise().maxCoeff();
    if (cores.box_inside(0, lo, hi)) {
      ++boxed;
      Eigen::Matrix<double, 3, 2> far_corners;
      far_corners << lo, hi;
      EXPECT_LT(separator.distance(hull, far_corners), 1e-12) << "trial " << trial;
      EXPECT_FALSE(separator.separate(hull, own).has_value()) << "trial " << trial;
    }
  }
  EXPECT_GT(certified, 400) << "the trials must exercise the certificate";
  EXPECT_GT(boxed, 20);
}

}  // namespace
}  // namespace foresight::mader
