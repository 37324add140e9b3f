#include "view/run_csv.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "view/view_error.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

constexpr const char* kHeader =
    "record,t,agent,object,k,x,y,z,vx,vy,vz,cov_xx,cov_xy,cov_xz,cov_yy,cov_yz,cov_zz,extra\n";

class RunCsvTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    path_ = fs::temp_directory_path() /
            ("foresight_run_csv_test_" + std::to_string(::getpid()) + "_" + name + ".csv");
  }
  void TearDown() override { fs::remove(path_); }

  std::string write(const std::string& text) const {
    std::ofstream(path_, std::ios::binary) << text;
    return path_.string();
  }

  /// Every row, copied out of the callback (its views die with it).
  struct Copied {
    std::size_t line;
    std::string record;
    double time;
    std::string agent;
    std::optional<std::int64_t> object, k;
    std::optional<Vec3> position, velocity;
    std::optional<Mat3> covariance;
    std::string extra;
  };
  std::vector<Copied> rows(const std::string& path) const {
    std::vector<Copied> out;
    read_run_csv(path, [&](const RunCsvRow& r) {
      out.push_back({r.line, std::string(r.record), r.time, std::string(r.agent), r.object, r.k,
                     r.position, r.velocity, r.covariance, std::string(r.extra)});
    });
    return out;
  }

  std::string error_of(const std::string& text) const {
    try {
      rows(write(text));
    } catch (const ViewError& error) {
      return error.what();
    }
    return "no error";
  }

  fs::path path_;
};

TEST_F(RunCsvTest, ReadsEveryFieldTyped) {
  const std::string path =
      write(std::string(kHeader) +
            "agent,0.5,uav0,,,1,2,3.25,-1,0,0.5,,,,,,,\n"
            "forecast,0.7,uav0,4,2,5,6,7,,,,0.04,0.001,0.002,0.05,0.003,0.06,0.45\n"
            "plan,0.8,\"a, \"\"b\"\"\",,,,,,,,,,,,,,,\"infeasible:kept: no\nsolution\"\n"
            "candidate,0.85,uav0,,0,1,1,1,,,,,,,,,,0.85\n");
  const auto all = rows(path);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].line, 2u);
  EXPECT_EQ(all[0].record, "agent");
  EXPECT_EQ(all[0].time, 0.5);
  EXPECT_EQ(all[0].agent, "uav0");
  EXPECT_FALSE(all[0].object);
  EXPECT_EQ(*all[0].position, Vec3(1, 2, 3.25));
  EXPECT_EQ(*all[0].velocity, Vec3(-1, 0, 0.5));
  EXPECT_FALSE(all[0].covariance);
  EXPECT_EQ(all[1].object, 4);
  EXPECT_EQ(all[1].k, 2);
  EXPECT_FALSE(all[1].velocity);
  const Mat3& c = *all[1].covariance;
  EXPECT_EQ(c(0, 0), 0.04);
  EXPECT_EQ(c(1, 0), 0.001);  // symmetric from the upper triangle
  EXPECT_EQ(c(2, 0), 0.002);
  EXPECT_EQ(c(2, 1), 0.003);
  EXPECT_EQ(c(2, 2), 0.06);
  EXPECT_EQ(all[1].extra, "0.45");
  EXPECT_EQ(all[2].agent, "a, \"b\"");  // RFC 4180 quotes undone
  EXPECT_EQ(all[2].extra, "infeasible:kept: no\nsolution");
  EXPECT_EQ(all[3].line, 6u);  // the quoted line break counts
}

TEST_F(RunCsvTest, ColumnsAreFoundByNameAndUnknownOnesIgnored) {
  const auto all = rows(write(
      "extra,t,record,agent,object,k,x,y,z,vx,vy,vz,cov_xx,cov_xy,cov_xz,cov_yy,cov_yz,cov_zz,"
      "later\n"
      "hello,1.5,plan,uav1,,,,,,,,,,,,,,,something new\n"));
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].record, "plan");
  EXPECT_EQ(all[0].time, 1.5);
  EXPECT_EQ(all[0].extra, "hello");
}

TEST_F(RunCsvTest, NonFiniteNumbersReadAsSuch) {
  const auto all = rows(write(std::string(kHeader) + "agent,2,u,,,nan,inf,-inf,0,0,0,,,,,,,\n"));
  EXPECT_TRUE(std::isnan(all[0].position->x()));
  EXPECT_EQ(all[0].position->y(), std::numeric_limits<double>::infinity());
}

TEST_F(RunCsvTest, ErrorsNameTheFileTheLineAndTheField) {
  const std::string where = path_.string() + ":3: ";
  EXPECT_EQ(error_of(std::string(kHeader) + "agent,0,u,,,1,2,3,0,0,0,,,,,,,\n" +
                     "agent,0.1,u,,,1,abc,3,0,0,0,,,,,,,\n"),
            where + "y is 'abc', not a number");
  EXPECT_EQ(error_of(std::string(kHeader) + "agent,0,u,,,1,2,3,0,0,0,,,,,,,\n" +
                     "agent,0.1,u,,,1,,3,0,0,0,,,,,,,\n"),
            where + "x to z must be all given or all empty");
  EXPECT_EQ(
      error_of(std::string(kHeader) + "agent,0,u,,,1,2,3,0,0,0,,,,,,,\n" + "agent,0.1,u,,,1,2,3\n"),
      where + "8 fields, but the header has 18");
  EXPECT_EQ(error_of(std::string(kHeader) + "agent,0,u,,,1,2,3,0,0,0,,,,,,,\n" +
                     "forecast,0.1,u,x7,0,1,2,3,,,,1,0,0,1,0,1,0\n"),
            where + "object is 'x7', not an integer");
  EXPECT_EQ(error_of(std::string(kHeader) + "agent,,u,,,1,2,3,0,0,0,,,,,,,\n"),
            path_.string() + ":2: t is '', not a number");
}

TEST_F(RunCsvTest, AFileThatIsNotARunLogIsRefused) {
  EXPECT_NE(error_of("time,x,y\n1,2,3\n").find("the header has no column 'record'"),
            std::string::npos);
  EXPECT_EQ(error_of(""), path_.string() + " is empty (no header, no rows)");
  EXPECT_NE(error_of(std::string(kHeader) + "plan,1,u,,,,,,,,,,,,,,,\"unterminated\n")
                .find("ends inside a quoted field"),
            std::string::npos);
  EXPECT_THROW(
      read_run_csv((path_.parent_path() / "no such file.csv").string(), [](const RunCsvRow&) {}),
      ViewError);
}

TEST_F(RunCsvTest, ALongFileStreamsAcrossBlocks) {
  std::string text = kHeader;
  const int count = 40000;  // about 1.8 MB: rows straddle the reader's 1 MiB blocks
  for (int i = 0; i < count; ++i)
    text +=
        "agent," + std::to_string(i) + ",uav0,,,1.5,-2.25," + std::to_string(i) + ",0,0,0,,,,,,,\n";
  int seen = 0;
  read_run_csv(write(text), [&](const RunCsvRow& row) {
    EXPECT_EQ(row.time, seen);
    EXPECT_EQ(row.position->z(), seen);
    EXPECT_EQ(row.position->y(), -2.25);
    EXPECT_EQ(row.line, static_cast<std::size_t>(seen + 2));
    ++seen;
  });
  EXPECT_EQ(seen, count);
}

TEST_F(RunCsvTest, AnExceptionFromTheCallbackPassesThrough) {
  const std::string path = write(std::string(kHeader) + "plan,1,u,,,,,,,,,,,,,,,x:committed\n");
  EXPECT_THROW(read_run_csv(path, [](const RunCsvRow&) { throw std::out_of_range("stop"); }),
               std::out_of_range);
}

}  // namespace
}  // namespace foresight
