#include "convert.hpp"

#include "ajar/task/vocabulary_idl.hpp"

namespace ajar::monitor {

TaskView from_msg(const ajar::msg::TaskStatus& s) {
  TaskView t;
  t.task_id = s.task_id();
  t.phase = task::phase_from_wire(s.phase());
  t.operation = task::operation_from_wire(s.operation());
  t.variant = {task::direction_from_wire(s.direction()), task::side_from_wire(s.side())};
  t.variants_total = s.variants_total();
  t.object_kind = task::object_kind_from_wire(s.object_kind());
  t.angle = s.angle();
  t.travel = s.travel();
  t.attempt = s.attempt();
  t.grasped = s.grasped();
  t.outcome = task::outcome_from_wire(s.outcome_kind());
  return t;
}

}  // namespace ajar::monitor
