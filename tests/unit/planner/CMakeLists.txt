# unit tests of the planner core (no DDS), driven by quasi-static door worlds (door_world.hpp).
ajar_add_gtest(planner_core_test
  SOURCES planner_core_test.cpp planner_retries_test.cpp pull_controller_test.cpp knowledge_patterns_test.cpp door_path_test.cpp
  LIBS ajar_planner_core
  LABELS unit planner)
# One test per sub-operation (components/planner/include/ajar/planner/ops/), each stepped alone
# by op_harness.hpp.
foreach(op grasp hook twist rotate pull push retreat)
  ajar_add_gtest(planner_${op}_op_test
    SOURCES ${op}_op_test.cpp
    LIBS ajar_planner_core
    LABELS unit planner)
endforeach()
# PullOp after a handle turn or a refusal (the turn held, the probe, a knob's chord).
ajar_add_gtest(planner_pull_op_turn_test SOURCES pull_op_turn_test.cpp LIBS ajar_planner_core LABELS unit planner)
# The node's refusal of unusable samples (node/convert.hpp; issue 16, found by tests/fuzz).
if(TARGET ajar_planner_node)
  ajar_add_gtest(planner_sample_checks_test SOURCES sample_checks_test.cpp LIBS ajar_planner_node LABELS unit planner)
endif()
