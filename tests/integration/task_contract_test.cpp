// The planner-monitor contract on task/status: what the planner's node writes (convert.hpp,
// to_msg) is what the monitor's node reads (convert.hpp, from_msg), field by typed field, for
// every operation, side and outcome; the display strings are written but never read. No DDS: the
// sample is converted in memory.
#include <gtest/gtest.h>

#include "ajar/planner/types.hpp"
#include "ajar/task/vocabulary_idl.hpp"
// Both nodes name their conversion header convert.hpp: included by path.
#include "../../components/monitor/node/convert.hpp"
#include "../../components/planner/node/convert.hpp"

namespace {

using namespace ajar;

planner::Status status(task::Phase phase, task::Operation op, task::VariantId v, task::Outcome outcome) {
  planner::Status s;
  s.task_id = "contract";
  s.phase = phase;
  s.operation = op;
  s.sub_operation = "some stage";  // display only
  s.variant = v;
  s.variants_total = 4;
  s.object_kind = task::ObjectKind::kDoor;
  s.angle = 0.3;
  s.travel = 0.2;
  s.attempt = 2;
  s.grasped = true;
  s.outcome = outcome;
  return s;
}

void expect_read_as_written(const planner::Status& s) {
  const msg::TaskStatus m = planner::to_msg(s);
  const monitor::TaskView t = monitor::from_msg(m);
  EXPECT_EQ(t.task_id, s.task_id);
  EXPECT_EQ(t.phase, s.phase);
  EXPECT_EQ(t.operation, s.operation);
  EXPECT_EQ(t.variant, s.variant);
  EXPECT_EQ(t.variants_total, s.variants_total);
  EXPECT_EQ(t.object_kind, s.object_kind);
  EXPECT_DOUBLE_EQ(t.angle, s.angle);
  EXPECT_DOUBLE_EQ(t.travel, s.travel);
  EXPECT_EQ(t.attempt, s.attempt);
  EXPECT_EQ(t.grasped, s.grasped);
  EXPECT_EQ(t.outcome, s.outcome);
  // For people: the names of the same values.
  EXPECT_EQ(m.phase_name(), task::to_string(s.phase));
  EXPECT_EQ(m.variant(), task::to_string(s.variant));
  EXPECT_EQ(m.outcome(), task::to_string(s.outcome));
}

TEST(TaskContract, TheMonitorReadsEveryOperationSideAndOutcomeThePlannerWrites) {
  for (int op = 0; op <= static_cast<int>(task::Operation::kPush); ++op)
    expect_read_as_written(status(task::Phase::kOpen, task::Operation(op), {task::Direction::kPull, task::Side::kNone},
                                  task::Outcome::kNone));
  for (int side = 0; side <= static_cast<int>(task::Side::kClockwise); ++side)
    for (task::Direction d : {task::Direction::kPush, task::Direction::kPull})
      expect_read_as_written(status(task::Phase::kOperateHandle, task::Operation::kTwist, {d, task::Side(side)},
                                    task::Outcome::kNone));
  for (int o = 0; o <= static_cast<int>(task::Outcome::kOutOfReach); ++o)
    expect_read_as_written(status(task::Phase::kFailed, task::Operation::kNone, {}, task::Outcome(o)));
}

TEST(TaskContract, TheMonitorIgnoresTheDisplayStrings) {
  msg::TaskStatus m = planner::to_msg(status(task::Phase::kOperateHandle, task::Operation::kRotateLever,
                                             {task::Direction::kPull, task::Side::kUp}, task::Outcome::kNone));
  m.sub_operation("twist");
  m.variant("push/left");
  m.phase_name("DONE");
  m.outcome("success");
  const monitor::TaskView t = monitor::from_msg(m);
  EXPECT_EQ(t.phase, task::Phase::kOperateHandle);
  EXPECT_EQ(t.operation, task::Operation::kRotateLever);
  EXPECT_EQ(t.variant, (task::VariantId{task::Direction::kPull, task::Side::kUp}));
  EXPECT_EQ(t.outcome, task::Outcome::kNone);
}

TEST(TaskContract, NumbersOutsideTheVocabularyReadAsNone) {
  msg::TaskStatus m;
  m.phase(200);
  m.operation(200);
  m.direction(200);
  m.side(200);
  m.outcome_kind(200);
  m.object_kind(200);
  const monitor::TaskView t = monitor::from_msg(m);
  EXPECT_EQ(t.phase, task::Phase::kIdle);
  EXPECT_EQ(t.operation, task::Operation::kNone);
  EXPECT_TRUE(t.variant.empty());
  EXPECT_EQ(t.outcome, task::Outcome::kNone);
  EXPECT_EQ(t.object_kind, task::ObjectKind::kUnknown);
}

}  // namespace
