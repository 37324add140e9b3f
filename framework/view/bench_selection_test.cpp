#include "view/bench_selection.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "bench/bench_directory.hpp"
#include "view/view_error.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

class BenchSelectionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ = (fs::temp_directory_path() /
             ("foresight_bench_selection_test_" + std::to_string(::getpid()) + "_" + name))
                .string();
    fs::remove_all(root_);
    axes_.algorithms = {"MADER", "POF+MADER"};
    axes_.motions = {"straight", "sinusoid"};
    axes_.speeds = {1.0, 5.0};
    axes_.noises = {"sigma 0.2"};
    axes_.first_seed = 3;
    axes_.seed_count = 2;
    BenchDirectory::for_bench(root_, axes_, identity());
  }
  void TearDown() override { fs::remove_all(root_); }

  static BenchIdentity identity() {
    BenchIdentity identity;
    identity.fingerprint = "fingerprint";
    identity.bench_file = "/somewhere/bench.yaml";
    return identity;
  }

  /// Writes an (empty) run.csv where the bench keeps the log of this run.
  void keep_log(std::size_t algorithm, std::size_t motion, std::size_t speed, std::uint64_t seed) {
    const BenchRun run{0, algorithm, motion, speed, 0, seed};
    const fs::path directory = run_output_directory(axes_, run, root_);
    fs::create_directories(directory);
    std::ofstream(directory / "run.csv") << "record\n";
  }

  std::string error_of(const BenchSelection& selection) const {
    try {
      select_bench_runs(root_, selection);
    } catch (const ViewError& error) {
      return error.what();
    }
    return "no error";
  }

  std::string root_;
  BenchAxes axes_;
};

TEST_F(BenchSelectionTest, FindsAnABPairByCellSeedAndAlgorithms) {
  keep_log(0, 1, 1, 4);
  keep_log(1, 1, 1, 4);
  EXPECT_TRUE(is_bench_directory(root_));
  // The cell's parts in any order; the noise axis has one value and may be left out.
  for (const std::string cell : {"sinusoid/5", "5/sinusoid", "sinusoid / 5ms / sigma 0.2"}) {
    const std::vector<SelectedRun> runs =
        select_bench_runs(root_, {cell, 4, {"POF+MADER", "MADER"}});
    ASSERT_EQ(runs.size(), 2u) << cell;
    EXPECT_EQ(runs[0].label, "POF+MADER");
    EXPECT_EQ(runs[0].directory, root_ + "/logs/POF+MADER/sinusoid/5ms/sigma_0.2/seed-4");
    EXPECT_EQ(runs[0].description, "POF+MADER / sinusoid / 5 m/s / sigma 0.2 / seed 4");
    EXPECT_EQ(runs[0].cell, (std::vector<std::string>{"sinusoid", "5 m/s", "sigma 0.2", "seed 4"}));
    EXPECT_EQ(runs[1].label, "MADER");
  }
}

TEST_F(BenchSelectionTest, EveryMistakeSaysWhatIsAllowed) {
  keep_log(0, 1, 1, 4);
  EXPECT_EQ(error_of({"sinusoid", 4, {"MADER"}}),
            "--cell must name the speed: the bench has several (1, 5 m/s)");
  EXPECT_EQ(error_of({"sinusoid/7", 4, {"MADER"}}),
            "--cell: '7' is none of the bench's motions (straight, sinusoid), speeds (1, 5 m/s) or "
            "noise settings (sigma 0.2)");
  EXPECT_EQ(error_of({"sinusoid/straight/5", 4, {"MADER"}}),
            "--cell names two motions ('straight' is the second)");
  EXPECT_EQ(error_of({"sinusoid/5", 9, {"MADER"}}),
            "--seed 9 is not one of the bench's seeds (3 to 4)");
  EXPECT_EQ(error_of({"sinusoid/5", 4, {"EGO"}}),
            "--algorithms: 'EGO' is not one of the bench's algorithms (MADER, POF+MADER)");
  EXPECT_EQ(error_of({"sinusoid/5", 4, {}}),
            "--algorithms names one algorithm or two (an A/B pair); the bench's are: MADER, "
            "POF+MADER");
  const std::string missing = error_of({"sinusoid/5", 4, {"MADER", "POF+MADER"}});
  EXPECT_NE(missing.find("kept no log of POF+MADER / sinusoid / 5 m/s / sigma 0.2 / seed 4"),
            std::string::npos)
      << missing;
  EXPECT_NE(missing.find("--keep-logs"), std::string::npos);
}

TEST_F(BenchSelectionTest, AxesThePipelinesSetAreLeftOutOfTheCell) {
  axes_.motions = {"configured"};
  axes_.speeds = {std::nan("")};
  axes_.noises = {"configured"};
  fs::remove_all(root_);
  BenchDirectory::for_bench(root_, axes_, identity());
  keep_log(1, 0, 0, 3);
  const std::vector<SelectedRun> runs = select_bench_runs(root_, {"", 3, {"POF+MADER"}});
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].cell, std::vector<std::string>{"seed 3"});
}

TEST_F(BenchSelectionTest, ARunDirectoryIsNotABench) {
  EXPECT_FALSE(is_bench_directory(root_ + "/logs"));
}

}  // namespace
}  // namespace foresight
