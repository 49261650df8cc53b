# The planner-monitor vocabulary: the enums of task/status and task/event without DDS, shared by
# both cores (planner and monitor), and the header that ties them to the generated IDL constants.
add_library(ajar_task_vocabulary STATIC src/vocabulary.cpp)
target_include_directories(ajar_task_vocabulary PUBLIC include)
