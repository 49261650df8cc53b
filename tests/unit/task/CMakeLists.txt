# The planner-monitor vocabulary (components/task), without DDS.
ajar_add_gtest(task_vocabulary_test
  SOURCES vocabulary_test.cpp
  LIBS ajar_task_vocabulary
  LABELS unit planner monitor)
