// `ajar world random --seed S -o FILE`: writes a loadable world; the same seed writes the same file.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <sstream>

#include "ajar/sim/cli.hpp"
#include "ajar/sim/world.hpp"
#include "ajar/sim/world_file.hpp"

namespace {

std::string run(const std::vector<std::string>& args) {
  CLI::App app("ajar");
  ajar::sim::add_cli_verbs(app);
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  app.parse(reversed);
  return "";
}

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(WorldRandomVerb, WritesALoadableWorldReproducibly) {
  const char* root = std::getenv("AJAR_SOURCE_DIR");
  const std::string robot = std::string(root ? root : ".") + "/deployments/robots/iiwa14.pbtxt";
  const std::string a = ::testing::TempDir() + "random_a.pbtxt", b = ::testing::TempDir() + "random_b.pbtxt";
  run({"world", "random", "--seed", "17", "-o", a, "--robot", robot});
  run({"world", "random", "--seed", "17", "-o", b, "--robot", robot});
  EXPECT_EQ(read(a), read(b));
  EXPECT_NE(read(a).find("random_17"), std::string::npos);
  auto w = ajar::sim::World::load(a, {});  // the robot path is written relative to the file
  EXPECT_NE(w, nullptr);
}

TEST(WorldRandomVerb, MissingRobotFileIsAClearError) {
  EXPECT_THROW(run({"world", "random", "--seed", "1", "-o", ::testing::TempDir() + "x.pbtxt", "--robot", "/nonexistent.pbtxt"}),
               CLI::ValidationError);
}

}  // namespace
