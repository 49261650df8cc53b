// ajar/runtime/data_files.hpp: <prefix>/share/ajar found from a binary's path, and the order in
// which a relative path is looked up (working directory first, then the install).
#include "ajar/runtime/data_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using ajar::runtime::find_data_file;
using ajar::runtime::installed_data_dir;

// A fake install <tmp>/prefix/{bin,share/ajar/deployments/x.pbtxt}, removed at the end.
class DataFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("ajar_data_files_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "prefix/bin");
    fs::create_directories(root_ / "prefix/share/ajar/deployments");
    std::ofstream(root_ / "prefix/share/ajar/deployments/x.pbtxt") << "name: \"x\"\n";
    fs::create_directories(root_ / "cwd/deployments");
    old_cwd_ = fs::current_path();
    fs::current_path(root_ / "cwd");
  }
  void TearDown() override {
    fs::current_path(old_cwd_);
    fs::remove_all(root_);
  }
  std::string share() const { return (root_ / "prefix/share/ajar").string(); }
  fs::path root_, old_cwd_;
};

TEST_F(DataFiles, InstalledDataDirIsShareAjarNextToTheBinarysFolder) {
  EXPECT_EQ(installed_data_dir((root_ / "prefix/bin/ajar").string()), share());
  // A build tree (bin/ without a share/ajar beside it) has none.
  EXPECT_EQ(installed_data_dir((root_ / "cwd/bin/ajar").string()), "");
}

TEST_F(DataFiles, ARelativePathMissingHereIsTakenFromTheInstall) {
  EXPECT_EQ(find_data_file("deployments/x.pbtxt", share()), share() + "/deployments/x.pbtxt");
}

TEST_F(DataFiles, AFileInTheWorkingDirectoryWinsOverTheInstall) {
  std::ofstream("deployments/x.pbtxt") << "name: \"mine\"\n";
  EXPECT_EQ(find_data_file("deployments/x.pbtxt", share()), "deployments/x.pbtxt");
}

TEST_F(DataFiles, AbsoluteAndUnknownPathsAreKeptForTheCallersError) {
  EXPECT_EQ(find_data_file("/nowhere/x.pbtxt", share()), "/nowhere/x.pbtxt");
  EXPECT_EQ(find_data_file("deployments/missing.pbtxt", share()), "deployments/missing.pbtxt");
  EXPECT_EQ(find_data_file("", share()), "");
}

}  // namespace
