// The output folder: one run's files only, whether the run completed, failed, or never started.
#include "runtime/output_folder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace foresight {
namespace {

namespace fs = std::filesystem;

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("foresight_output_folder_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  /// The names in `folder`, sorted.
  static std::vector<std::string> names_in(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  /// A run that writes `files` (name -> contents) into its folder `out`.
  void run_writing(const std::vector<std::pair<std::string, std::string>>& files) {
    OutputFolder folder((root_ / "out").string());
    for (const auto& [name, text] : files) std::ofstream(fs::path(folder.staging()) / name) << text;
    folder.publish();
  }

  fs::path root_;
};

TEST_F(OutputFolderTest, APublishedRunReplacesThePreviousRunsFilesOnly) {
  fs::create_directories(root_ / "out");
  std::ofstream(root_ / "out" / "notes.txt") << "the user's own";
  run_writing({{"run.csv", "first"}, {"plan.json", "first"}});
  run_writing({{"run.csv", "second"}, {"summary.json", "second"}});
  EXPECT_EQ(names_in(root_ / "out"),
            (std::vector<std::string>{".foresight-run", "notes.txt", "run.csv", "summary.json"}));
  std::ifstream csv(root_ / "out" / "run.csv");
  std::string text;
  std::getline(csv, text);
  EXPECT_EQ(text, "second");
}

TEST_F(OutputFolderTest, ARunThatNeverStartedLeavesNothing) {
  {
    OutputFolder folder((root_ / "never").string());
    EXPECT_TRUE(fs::is_directory(folder.staging()));
  }
  EXPECT_FALSE(fs::exists(root_ / "never"));
  run_writing({{"run.csv", "kept"}});
  { OutputFolder folder((root_ / "out").string()); }
  EXPECT_EQ(names_in(root_ / "out"), (std::vector<std::string>{".foresight-run", "run.csv"}));
}

TEST_F(OutputFolderTest, TheStagingFolderOfAKilledRunIsRemovedAtTheNextPublish) {
  // pid 2^22 + 1 is above the kernel's largest: no process has it.
  fs::create_directories(root_ / "out" / ".staging-4194305");
  run_writing({{"run.csv", "x"}});
  EXPECT_EQ(names_in(root_ / "out"), (std::vector<std::string>{".foresight-run", "run.csv"}));
}

TEST_F(OutputFolderTest, AScratchFolderIsGoneWithItsObject) {
  std::string path;
  {
    const OutputFolder scratch = OutputFolder::scratch();
    path = scratch.staging();
    std::ofstream(fs::path(path) / "run.csv") << "x";
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(OutputFolderTest, AFolderThatCannotBeMadeIsSaidSoAndNamed) {
  std::ofstream(root_ / "file") << "in the way";
  EXPECT_THROW(OutputFolder((root_ / "file" / "out").string()), OutputFolderError);
  EXPECT_NE(output_folder_problem((root_ / "file").string()).find("is not a folder"),
            std::string::npos);
  EXPECT_NE(output_folder_problem((root_ / "file" / "deeper").string()).find("is not a folder"),
            std::string::npos);
  EXPECT_EQ(output_folder_problem((root_ / "new" / "deeper").string()), "");
  EXPECT_FALSE(fs::exists(root_ / "new")) << "checking must create nothing";
}

}  // namespace
}  // namespace foresight
