// The tables `ajar eval` prints (plain text, fixed columns), as the papers print them:
//   trials_table     one line per trial: world, type, direction, outcome (truth), the monitor's
//                    verdict, time to open, peak force at the wrist, wall time;
//   stage_table      seed 001's Table I shape, per door type (fixture/handle/direction): how many
//                    passed each stage. Stages from the planner's phases on task/status:
//                      approach            reached GRASP or later (the arm at the handle),
//                      segment and touch   perception FOUND it within 3 cm of the true grip, and
//                                          the planner reached OPERATE_HANDLE or later,
//                      operate the handle  reached OPEN or later,
//                      open                OPENED (of the openable),
//                      determine if locked the locked / blocked reported as such, and the
//                                          openable not reported so (of all);
//   summary_table    the GroupSummary rows (all, per handle type, per direction);
//   perception_table per handle type, as seed 002's Table I counts it but on the trials' own views:
//                    found (a FOUND door/observation), type right, mean grip-point error and door
//                    normal error of the first FOUND observation against the truth;
//   strategy_table   seed 000's comparison for `--strategy all`: success, peak force, time to open
//                    per strategy over the same worlds (orientation error is not measured).
#pragma once

#include <string>

#include "config/eval.pb.h"

namespace ajar::eval {

std::string trials_table(const ajar::config::EvalReport& report);
std::string stage_table(const ajar::config::EvalReport& report);
std::string summary_table(const ajar::config::EvalReport& report);
std::string strategy_table(const ajar::config::EvalReport& report);
std::string perception_table(const ajar::config::EvalReport& report);

/// Short name of an outcome ("OPENED", "TIMED_OUT", ...).
std::string outcome_name(ajar::config::TrialOutcome outcome);

}  // namespace ajar::eval
