// Samples motion: reading t,x,y,z files, interpolating them, and naming file:line on bad input.
#include "world/samples_motion.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "world/motion.hpp"
#include "world/rejection_message.hpp"

namespace foresight {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

class SamplesMotionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = fs::path(::testing::TempDir()) / "foresight_world_samples" / test->name();
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  std::string write(const std::string& name, const std::string& content) const {
    const fs::path path = directory_ / name;
    std::ofstream(path, std::ios::binary) << content;
    return path.string();
  }

  static ObstacleSpec samples_spec(const std::string& file) {
    ObstacleSpec spec;
    spec.kind = MotionKind::samples;
    spec.samples_file = file;
    return spec;
  }

  /// The message make_motion throws for the file `content`, prefixed by nothing else.
  std::string rejection(const std::string& content, std::string* path) const {
    *path = write("bad.csv", content);
    SCOPED_TRACE("the file:\n" + content);
    return testing::rejection_message([&] { make_motion(samples_spec(*path), ""); });
  }

  fs::path directory_;
};

// The three samples of natural_cubic_spline_test.cpp (x is the hand-derived spline there), with
// a comment, blank lines, spaces, a '+' sign and Windows line ends.
constexpr const char* kThreePoints =
    "# recorded truth\r\n"
    " t , x , y , z \r\n"
    "\r\n"
    "0, 0, 1, 5\r\n"
    "1.0, 1, 3, +5\r\n"
    "   # a comment between rows\r\n"
    "3, 0, 7, 5e0\r\n";

TEST_F(SamplesMotionTest, InterpolatesTheSamplesWithTheNaturalSpline) {
  const auto motion = make_motion(samples_spec(write("three.csv", kThreePoints)), "");
  const double t = 0.5;  // x on [0, 1] is -t^3/4 + 5t/4
  EXPECT_LT((motion->position(t) - Vec3(-0.25 * t * t * t + 1.25 * t, 2.0 * t + 1.0, 5.0)).norm(),
            1e-14);
  EXPECT_LT((motion->velocity(t) - Vec3(-0.75 * t * t + 1.25, 2.0, 0.0)).norm(), 1e-14);
  EXPECT_LT((motion->position(3.0) - Vec3(0.0, 7.0, 5.0)).norm(), 1e-14);
}

TEST_F(SamplesMotionTest, HoldsTheEndPositionsWithZeroVelocityOutsideTheSamples) {
  const auto motion = make_motion(samples_spec(write("three.csv", kThreePoints)), "");
  EXPECT_LT((motion->position(-2.0) - Vec3(0.0, 1.0, 5.0)).norm(), 1e-14);
  EXPECT_EQ(motion->velocity(-2.0), Vec3::Zero());
  EXPECT_LT((motion->position(10.0) - Vec3(0.0, 7.0, 5.0)).norm(), 1e-14);
  EXPECT_EQ(motion->velocity(3.5), Vec3::Zero());
}

TEST_F(SamplesMotionTest, ResolvesARelativePathAgainstTheBaseDirectory) {
  write("relative.csv", kThreePoints);
  const auto motion = make_motion(samples_spec("relative.csv"), directory_.string());
  EXPECT_LT((motion->position(1.0) - Vec3(1.0, 3.0, 5.0)).norm(), 1e-14);
}

TEST_F(SamplesMotionTest, NamesAMissingFile) {
  const std::string missing = (directory_ / "missing.csv").string();
  try {
    make_motion(samples_spec(missing), "");
    FAIL() << "a missing file was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr(missing + ": cannot open the samples file"));
  }
}

TEST_F(SamplesMotionTest, RejectsAnEmptyFileName) {
  EXPECT_THROW(make_motion(samples_spec(""), directory_.string()), std::invalid_argument);
}

TEST_F(SamplesMotionTest, NamesFileAndLineOfEachMalformedCase) {
  struct Case {
    const char* content;
    const char* expected;  ///< after "<path>:"
  };
  const Case cases[] = {
      {"", "1: no header line 't,x,y,z'"},
      {"# only a comment\n", "1: no header line"},
      {"# comment\ntime,x,y,z\n0,0,0,0\n1,1,1,1\n",
       "2: expected the header 't,x,y,z', found 'time,x,y,z'"},
      {"t,x,y\n0,0,0\n", "1: expected the header"},
      {"t,x,y,z\n0,0,0,0\n1,1,1\n", "3: expected 4 cells (t,x,y,z), found 3"},
      {"t,x,y,z\n0,0,0,0\n1,1,1,1,1\n", "3: expected 4 cells (t,x,y,z), found 5"},
      {"t,x,y,z\n0,0,0,0\n1,abc,1,1\n", "3: column x: 'abc' is not a finite number"},
      {"t,x,y,z\n0,0,0,0\n1,1,,1\n", "3: column y: '' is not a finite number"},
      {"t,x,y,z\n0,0,0,0\n1,1,1,nan\n", "3: column z: 'nan' is not a finite number"},
      {"t,x,y,z\n0,0,0,0\n1.5x,1,1,1\n", "3: column t: '1.5x' is not a finite number"},
      {"t,x,y,z\n0,0,0,0\n\n1,1,1,1\n1,2,2,2\n",
       "5: t = 1 is not greater than the previous row's t (line 4)"},
      {"t,x,y,z\n2,0,0,0\n1,1,1,1\n", "3: t = 1 is not greater"},
      {"t,x,y,z\n0,0,0,0\n",
       "2: found 1 data row(s) after the header; a samples file needs at least 2"},
      {"t,x,y,z\n", "1: found 0 data row(s)"},
  };
  for (const Case& c : cases) {
    std::string path;
    EXPECT_THAT(rejection(c.content, &path), HasSubstr(path + ":" + c.expected))
        << "file content:\n"
        << c.content;
  }
}

}  // namespace
}  // namespace foresight
