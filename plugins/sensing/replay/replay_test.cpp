#include "replay.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "foresight/errors.hpp"
#include "foresight/testing/sensing_conformance.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

class ReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    directory_ = fs::temp_directory_path() /
                 ("foresight_replay_test_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  std::string write(const std::string& name, const std::string& contents) const {
    const fs::path path = directory_ / name;
    std::ofstream(path, std::ios::binary) << contents;
    return path.string();
  }

  /// A replay configured with `file` relative to the test's directory.
  std::unique_ptr<Replay> configured(const std::string& file,
                                     std::map<std::string, ParamValue> given = {},
                                     const RunBounds& run = {}) const {
    auto replay = std::make_unique<Replay>();
    given.emplace("file", file);
    std::vector<ParamIssue> issues;
    const std::optional<Params> params = resolve(replay->parameters(), given, &issues);
    if (!params) throw std::logic_error(issues.front().message);
    PluginContext context;
    context.base_directory = directory_.string();
    context.run = run;
    replay->configure(*params, context);
    return replay;
  }

  /// The message of the ConfigurationError that configuring with `contents` throws.
  std::string error_for(const std::string& contents, const RunBounds& run = {}) const {
    write("bad.csv", contents);
    try {
      configured("bad.csv", {}, run);
    } catch (const ConfigurationError& error) {
      return error.what();
    }
    ADD_FAILURE() << "no error for:\n" << contents;
    return {};
  }

  std::string path_of(const std::string& name) const { return (directory_ / name).string(); }

  fs::path directory_;
};

std::vector<Measurement> poll(Replay& replay, double now) {
  std::vector<Measurement> out;
  replay.poll(now, out);
  return out;
}

TEST_F(ReplayTest, ReadsBackWhatWasWritten) {
  write("flight.csv",
        "# recorded by a test\n"
        "t, id, x, y, z\n"
        "\n"
        "0.0, 3, 1.5, -2.25, 0.75   # first fix\n"
        "0.01,4,10,20,30\r\n"
        "0.01, 3, 1.625, -2.25, 0.8\n"
        "0.02, -7, 1e-3, +2, 0\n");
  const auto replay = configured("flight.csv", {{"variance", std::vector<double>{0.01, 0.02, 0.03}},
                                                {"size", std::vector<double>{0.3, 0.4, 0.5}}});
  EXPECT_EQ(replay->path(), path_of("flight.csv"));
  ASSERT_EQ(replay->size(), 4u);
  const std::vector<Measurement> all = poll(*replay, 1.0);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].time, 0.0);
  EXPECT_EQ(all[0].obstacle, 3);
  EXPECT_EQ(all[0].position, Vec3(1.5, -2.25, 0.75));
  EXPECT_EQ(all[1].obstacle, 4);
  EXPECT_EQ(all[1].position, Vec3(10, 20, 30));
  EXPECT_EQ(all[2].obstacle, 3);  // equal times keep file order
  EXPECT_EQ(all[2].time, 0.01);
  EXPECT_EQ(all[3].obstacle, -7);
  EXPECT_EQ(all[3].position, Vec3(1e-3, 2, 0));
  for (const Measurement& m : all) {
    EXPECT_EQ(m.covariance, Mat3(Vec3(0.01, 0.02, 0.03).asDiagonal()));
    EXPECT_TRUE(m.half_extent.isApprox(Vec3(0.15, 0.2, 0.25)));
    EXPECT_EQ(measurement_defect(m), nullptr);
  }
}

TEST_F(ReplayTest, DefaultsAreUnknownCovarianceAndThePapersBox) {
  write("flight.csv", "t,id,x,y,z\n0,1,0,0,0\n");
  const std::vector<Measurement> all = poll(*configured("flight.csv"), 0.0);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].covariance, Mat3::Zero());
  EXPECT_TRUE(all[0].half_extent.isApprox(Vec3::Constant(0.15)));
}

TEST_F(ReplayTest, PollDeliversEachHalfOpenWindowOnce) {
  write("flight.csv", "t,id,x,y,z\n0.1,1,0,0,0\n0.2,1,1,0,0\n0.2,2,2,0,0\n0.35,1,3,0,0\n");
  const auto replay = configured("flight.csv", {{"time_offset", 10.0}});
  EXPECT_TRUE(poll(*replay, 10.05).empty());
  EXPECT_EQ(poll(*replay, 10.1).size(), 1u);  // a time equal to `now` is included
  EXPECT_TRUE(poll(*replay, 10.1).empty());
  const std::vector<Measurement> window = poll(*replay, 10.3);
  ASSERT_EQ(window.size(), 2u);
  EXPECT_EQ(window[0].time, 0.2 + 10.0);
  EXPECT_EQ(window[1].obstacle, 2);
  EXPECT_EQ(poll(*replay, 100.0).size(), 1u);
  EXPECT_TRUE(poll(*replay, 200.0).empty());
  std::vector<Measurement> out;
  EXPECT_THROW(replay->poll(std::nan(""), out), std::invalid_argument);
}

TEST_F(ReplayTest, ResolvesRelativePathsAgainstTheBaseDirectory) {
  fs::create_directories(directory_ / "recordings");
  write("recordings/run.csv", "t,id,x,y,z\n0,1,0,0,0\n");
  EXPECT_EQ(configured("recordings/run.csv")->path(), path_of("recordings/run.csv"));
  // An absolute path is used as it is.
  EXPECT_EQ(configured(path_of("recordings/run.csv"))->size(), 1u);
}

TEST_F(ReplayTest, MissingFileNamesThePath) {
  try {
    configured("nowhere.csv");
    FAIL() << "expected a ConfigurationError";
  } catch (const ConfigurationError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path_of("nowhere.csv")), std::string::npos) << message;
    EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
  }
}

/// `message` names bad.csv at `line` and contains `what`.
void expect_error_at(const std::string& message, const std::string& file, int line,
                     const std::string& what) {
  EXPECT_NE(message.find(file + ":" + std::to_string(line) + ": "), std::string::npos) << message;
  EXPECT_NE(message.find(what), std::string::npos) << message;
}

TEST_F(ReplayTest, EveryDefectIsReportedWithItsLine) {
  const std::string file = path_of("bad.csv");
  expect_error_at(error_for("# header missing\nt,id,x,y\n0,1,0,0,0\n"), file, 2,
                  "expected the header `t,id,x,y,z`, found `t,id,x,y`");
  expect_error_at(error_for("time,id,x,y,z\n"), file, 1, "expected the header");
  expect_error_at(error_for("t,id,x,y,z\n0,1,0,0,0\n0.1,1,0,0\n"), file, 3,
                  "expected 5 columns (t,id,x,y,z), found 4");
  expect_error_at(error_for("t,id,x,y,z\n0,1,0,0,0,9\n"), file, 2, "found 6");
  expect_error_at(error_for("t,id,x,y,z\n0,1,abc,0,0\n"), file, 2,
                  "column `x`: `abc` is not a number");
  expect_error_at(error_for("t,id,x,y,z\n0,1,0,,0\n"), file, 2, "column `y`: `` is not a number");
  expect_error_at(error_for("t,id,x,y,z\n0,1.5,0,0,0\n"), file, 2,
                  "column `id`: `1.5` is not an integer");
  expect_error_at(error_for("t,id,x,y,z\n0,one,0,0,0\n"), file, 2,
                  "column `id`: `one` is not an integer");
  expect_error_at(error_for("t,id,x,y,z\n0,1,0,0,nan\n"), file, 2,
                  "column `z`: `nan` is not finite");
  expect_error_at(error_for("t,id,x,y,z\ninf,1,0,0,0\n"), file, 2,
                  "column `t`: `inf` is not finite");
  expect_error_at(error_for("t,id,x,y,z\n0,1,0,0,0\n\n# gap\n0.5,1,0,0,0\n0.4,2,0,0,0\n"), file, 6,
                  "time 0.4 is earlier than the time on line 5");
  expect_error_at(error_for("t,id,x,y,z\n0,1,1e9,0,0\n"), file, 2, "implausibly far");
}

// Issue 15: a file saved with a UTF-8 byte-order mark was refused with a message showing no
// difference ("expected the header `t,id,x,y,z`, found `t,id,x,y,z`").
TEST_F(ReplayTest, AByteOrderMarkIsAcceptedAndInvisibleBytesAreShown) {
  write("bom.csv", "\xEF\xBB\xBFt,id,x,y,z\r\n0,1,2,3,4\r\n");
  const auto replay = configured("bom.csv");
  const std::vector<Measurement> all = poll(*replay, 1.0);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].position, Vec3(2.0, 3.0, 4.0));
  const std::string file = path_of("bad.csv");
  expect_error_at(error_for("t,id,x,y,z\xC2\xA0\n0,1,0,0,0\n"), file, 1,
                  "found `t,id,x,y,z\\xC2\\xA0`");
  expect_error_at(error_for("t,id,x,y,z\n0,1,0\x01,0,0\n"), file, 2,
                  "column `x`: `0\\x01` is not a number");
}

TEST_F(ReplayTest, RefusesMoreRowsThanTheRunsMeasurementLimit) {
  RunBounds run;
  run.limits.max_measurements = 2;
  write("two.csv", "t,id,x,y,z\n0,1,0,0,0\n0.1,1,0,0,0\n");
  EXPECT_NO_THROW(configured("two.csv", {}, run));
  expect_error_at(error_for("t,id,x,y,z\n0,1,0,0,0\n0.1,1,0,0,0\n0.2,1,0,0,0\n", run),
                  path_of("bad.csv"), 4,
                  "more than 2 measurements, the run's limits.max_measurements");
}

TEST_F(ReplayTest, EmptyFilesAreErrors) {
  EXPECT_NE(error_for("").find("no header line"), std::string::npos);
  EXPECT_NE(error_for("# only a comment\n\n").find("no header line"), std::string::npos);
  EXPECT_NE(error_for("t,id,x,y,z\n# nothing recorded\n").find("no measurements"),
            std::string::npos);
}

TEST_F(ReplayTest, DirectoryIsNotAFile) {
  fs::create_directories(directory_ / "folder.csv");
  try {
    configured("folder.csv");
    FAIL() << "expected a ConfigurationError";
  } catch (const ConfigurationError& error) {
    EXPECT_NE(std::string(error.what()).find("is a directory"), std::string::npos) << error.what();
  }
}

TEST_F(ReplayTest, SchemaRequiresTheFileAndChecksLists) {
  const Replay replay;
  std::vector<ParamIssue> issues;
  EXPECT_FALSE(resolve(replay.parameters(), {}, &issues));
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].name, "file");
  EXPECT_FALSE(resolve(
      replay.parameters(),
      {{"file", std::string("a.csv")}, {"variance", std::vector<double>{0.1, 0.1}}}, &issues));
  EXPECT_FALSE(resolve(
      replay.parameters(),
      {{"file", std::string("a.csv")}, {"size", std::vector<double>{0.3, -0.3, 0.3}}}, &issues));
}

TEST_F(ReplayTest, ConformsToTheSensingContract) {
  write("flight.csv", "t,id,x,y,z\n0,1,0,0,0\n0.05,1,0.1,0,0\n0.05,2,3,0,0\n0.5,1,1,0,0\n");
  Replay replay;
  testing::SensingConformanceOptions options;
  options.params = {{"file", std::string("flight.csv")}};
  options.context.base_directory = directory_.string();
  options.polls = 30;
  testing::expect_sensing_conforms(replay, options);
}

}  // namespace
}  // namespace foresight
