# unit tests of the planner core (no DDS), driven by quasi-static door worlds (door_world.hpp).
ajar_add_gtest(planner_core_test
  SOURCES test_planner_core.cpp test_knowledge_patterns.cpp test_door_path.cpp
  LIBS ajar_planner_core
  LABELS unit planner)
