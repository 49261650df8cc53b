// The vocabulary's names: every value has its own, and parse reads back what to_string wrote.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "ajar/task/vocabulary.hpp"

namespace ajar::task {
namespace {

template <class Enum>
void expect_names_distinct_and_parsed_back(Enum last) {
  std::set<std::string> names;
  for (int i = 0; i <= static_cast<int>(last); ++i) {
    const Enum e = static_cast<Enum>(i);
    const std::string name = to_string(e);
    EXPECT_NE(name, "?") << i;
    EXPECT_TRUE(names.insert(name).second) << name << " twice";
    Enum read{};
    ASSERT_TRUE(parse(name, read)) << name;
    EXPECT_EQ(read, e) << name;
  }
}

TEST(TaskVocabulary, OperationsDirectionsAndSidesReadBackTheirNames) {
  expect_names_distinct_and_parsed_back(Operation::kPush);
  expect_names_distinct_and_parsed_back(Direction::kPull);
  expect_names_distinct_and_parsed_back(Side::kClockwise);
  Direction d = Direction::kPush;
  EXPECT_TRUE(parse("", d));
  EXPECT_EQ(d, Direction::kAuto);
  Side s;
  EXPECT_FALSE(parse("sideways", s));
  EXPECT_FALSE(parse("Left", s));
}

TEST(TaskVocabulary, EveryPhaseOutcomeAndEventHasItsOwnName) {
  std::set<std::string> names;
  for (int i = 0; i <= static_cast<int>(Phase::kFailed); ++i) EXPECT_TRUE(names.insert(to_string(Phase(i))).second);
  names.clear();
  for (int i = 0; i <= static_cast<int>(Outcome::kOutOfReach); ++i)
    EXPECT_TRUE(names.insert(to_string(Outcome(i))).second) << i;
  names.clear();
  for (int i = 0; i <= static_cast<int>(EventKind::kComponentLost); ++i)
    EXPECT_TRUE(names.insert(to_string(EventKind(i))).second) << i;
  EXPECT_STREQ(to_string(EventKind::kWrongDirection), "WRONG_DIRECTION");
  EXPECT_STREQ(to_string(Phase::kOperateHandle), "OPERATE_HANDLE");
  EXPECT_STREQ(to_string(Outcome::kNone), "");
}

TEST(TaskVocabulary, AVariantIsItsDirectionAndSide) {
  const VariantId none;
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(to_string(none), "");
  const VariantId push_left{Direction::kPush, Side::kLeft}, pull_none{Direction::kPull, Side::kNone};
  EXPECT_FALSE(pull_none.empty());
  EXPECT_EQ(to_string(push_left), "push/left");
  EXPECT_EQ(to_string(pull_none), "pull/none");
  EXPECT_NE(push_left, pull_none);
  EXPECT_TRUE(push_left < pull_none || pull_none < push_left);
  EXPECT_TRUE(is_verdict(EventKind::kPartial));
  EXPECT_FALSE(is_verdict(EventKind::kSlip));
  EXPECT_FALSE(active(Phase::kDone));
  EXPECT_TRUE(active(Phase::kCheck));
}

}  // namespace
}  // namespace ajar::task
