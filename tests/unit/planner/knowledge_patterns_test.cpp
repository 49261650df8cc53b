// KnowledgeBasePatterns: the prior knowledge of the knowledge base orders the variants, each
// attempt updates it on disk, and a corrupt file is refused without being overwritten.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "ajar/planner/knowledge_patterns.hpp"
#include "ajar/planner/ops/op_context.hpp"

namespace {

using namespace ajar::planner;
namespace fs = std::filesystem;

// This process's scratch folder, removed when the process ends (CTest runs every case as its
// own process: 171 of them had been left in /tmp).
const fs::path& scratch_dir() {
  static const struct Scratch {
    fs::path dir = fs::path(testing::TempDir()) / ("ajar_kb_" + std::to_string(::getpid()));
    ~Scratch() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  } scratch;
  return scratch.dir;
}

std::string temp_path(const std::string& name) {
  const fs::path& dir = scratch_dir();
  fs::create_directories(dir);
  const fs::path p = dir / name;
  fs::remove(p);
  return p.string();
}

DoorView lever_door() {
  DoorView d;
  d.found = true;
  d.type = HandleType::kLever;
  d.hinge_side = 2;
  return d;
}

TEST(KnowledgePatterns, MissingFileStartsEmptyWithTheBuiltinOrderAndIsCreatedOnTheFirstAttempt) {
  const std::string path = temp_path("sub/dir/kb.pb");
  std::string error;
  auto kb = KnowledgeBasePatterns::open(path, error);
  ASSERT_TRUE(kb) << error;
  EXPECT_FALSE(kb->existed());
  auto v = kb->variants(HandleType::kLever, Direction::kAuto, lever_door());
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v.front().direction, Direction::kPull) << "no prior: a lever is grasped and pulled first";
  EXPECT_FALSE(fs::exists(path));
  // The pull failed, the grasped push worked: the file now says so.
  kb->record(HandleType::kLever, v.front(), false);
  kb->record(HandleType::kLever, make_grasped_lever_push(ajar::task::Side::kDown), true);
  EXPECT_EQ(kb->take_save_error(), "");
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));

  // A new planner (the next task, or the next run) reads it and pushes first.
  auto again = KnowledgeBasePatterns::open(path, error);
  ASSERT_TRUE(again) << error;
  EXPECT_TRUE(again->existed());
  ASSERT_EQ(again->knowledge().types_size(), 1);
  const auto& prior = again->knowledge().types(0).prior();
  EXPECT_EQ(again->knowledge().types(0).handle_type(), "lever");
  EXPECT_EQ(prior.pull_successes(), 0u);
  EXPECT_EQ(prior.push_successes(), 1u);
  EXPECT_EQ(prior.failures(), 1u);
  EXPECT_EQ(prior.last_successful_direction(), "push");
  auto w = again->variants(HandleType::kLever, Direction::kAuto, lever_door());
  ASSERT_FALSE(w.empty());
  EXPECT_EQ(w.front().direction, Direction::kPush);
  // A requested direction still wins over the prior.
  EXPECT_EQ(again->variants(HandleType::kLever, Direction::kPull, lever_door()).front().direction, Direction::kPull);
}

TEST(KnowledgePatterns, KnobTurningSenseThatWorkedGoesFirst) {
  const std::string path = temp_path("knob.pb");
  std::string error;
  auto kb = KnowledgeBasePatterns::open(path, error);
  ASSERT_TRUE(kb) << error;
  DoorView d = lever_door();
  d.type = HandleType::kKnob;
  const auto first = kb->variants(HandleType::kKnob, Direction::kPull, d).front();
  const Variant other = make_variant(HandleType::kKnob, Direction::kPull, -side_sign(first.side));
  kb->record(HandleType::kKnob, other, true);
  EXPECT_EQ(kb->variants(HandleType::kKnob, Direction::kPull, d).front().name(), other.name());
}

TEST(KnowledgePatterns, CorruptFileIsAnErrorAndIsLeftAsItWas) {
  const std::string path = temp_path("corrupt.pb");
  {
    std::ofstream f(path, std::ios::binary);
    f << "\xff\xff\xff\xff not a protobuf";
  }
  const auto size = fs::file_size(path);
  std::string error;
  auto kb = KnowledgeBasePatterns::open(path, error);
  EXPECT_FALSE(kb);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("ajar kb build"), std::string::npos) << "says what to do: " << error;
  EXPECT_EQ(fs::file_size(path), size);
}

TEST(KnowledgePatterns, KeepsThePerceptionTemplatesItDidNotWrite) {
  const std::string path = temp_path("templates.pb");
  ajar::config::KnowledgeBase base;
  base.set_version(1);
  auto* t = base.add_templates();
  t->set_object("lever_round_13");
  t->set_handle_type("lever");
  t->add_views()->add_vfh(0.25f);
  {
    std::ofstream f(path, std::ios::binary);
    ASSERT_TRUE(base.SerializeToOstream(&f));
  }
  std::string error;
  auto kb = KnowledgeBasePatterns::open(path, error);
  ASSERT_TRUE(kb) << error;
  kb->record(HandleType::kLever, make_variant(HandleType::kLever, Direction::kPush, 1), true);
  ajar::config::KnowledgeBase read;
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(read.ParseFromIstream(&in));
  ASSERT_EQ(read.templates_size(), 1);
  EXPECT_EQ(read.templates(0).object(), "lever_round_13");
  EXPECT_FLOAT_EQ(read.templates(0).views(0).vfh(0), 0.25f);
  ASSERT_EQ(read.types_size(), 1);
  EXPECT_EQ(read.types(0).prior().push_successes(), 1u);
}

TEST(PriorKey, NamesADirectionOrOneSideOfItAndReadsItsNameBack) {
  const PriorKey direction{HandleType::kLever, Direction::kPush, std::nullopt};
  const PriorKey side{HandleType::kKnob, Direction::kPull, Side::kCounterClockwise};
  EXPECT_EQ(to_string(direction), "lever/push");
  EXPECT_EQ(to_string(side), "knob/pull/ccw");
  for (const PriorKey& k : {direction, side}) {
    PriorKey read;
    ASSERT_TRUE(parse_prior_key(to_string(k), read)) << to_string(k);
    EXPECT_EQ(read, k);
  }
  PriorKey read;
  EXPECT_FALSE(parse_prior_key("lever/push/push/left", read)) << "the old ad hoc key is not a key";
  EXPECT_FALSE(parse_prior_key("lever/sideways", read));
  EXPECT_FALSE(parse_prior_key("lever", read));
}

TEST(PriorKey, BuiltinPatternsCountADirectionAndItsSideApart) {
  BuiltinPatterns b;
  b.record(HandleType::kLever, make_variant(HandleType::kLever, Direction::kPull, -1), true);
  const auto& prior = b.prior();
  ASSERT_EQ(prior.size(), 2u);
  EXPECT_EQ(prior.at(PriorKey{HandleType::kLever, Direction::kPull, std::nullopt}), 1);
  EXPECT_EQ(prior.at(PriorKey{HandleType::kLever, Direction::kPull, Side::kUp}), 1);
}

}  // namespace
