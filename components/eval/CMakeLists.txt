# components/eval: `ajar eval` (issue 12).
#   ajar_eval_core      judging from sim/truth, summary, shards, merge, tables (no DDS; unit-tested)
#   ajar_eval_observer  the lockstep observer of emulated runs (header only; tests use it too)
#   ajar_eval_run       a trial through `ajar launch`, and the campaign (DDS, trace recorder)
#   ajar_eval_cli       the `ajar eval` verb, linked into the `ajar` command
# Built after hw_emulators (it uses the world's truth and the trace recorder).
add_library(ajar_eval_core STATIC src/judge.cpp src/summary.cpp src/campaign.cpp src/tables.cpp src/svg.cpp
  src/index_page.cpp)
target_include_directories(ajar_eval_core PUBLIC include)
target_link_libraries(ajar_eval_core PUBLIC ajar_config ajar_sim_core)

add_library(ajar_eval_observer INTERFACE)
target_include_directories(ajar_eval_observer INTERFACE run/include)
target_link_libraries(ajar_eval_observer INTERFACE ajar_runtime ajar_msgs)

add_library(ajar_eval_run STATIC run/trial_runner.cpp run/campaign_runner.cpp)
target_include_directories(ajar_eval_run PUBLIC run/include)
target_link_libraries(ajar_eval_run PUBLIC ajar_eval_core ajar_eval_observer PRIVATE ajar_sim_cli Threads::Threads)

add_library(ajar_eval_cli STATIC cli/eval_cli.cpp)
target_link_libraries(ajar_eval_cli PUBLIC CLI11::CLI11 PRIVATE ajar_eval_run)

#   ajar_eval_report    `ajar report TRACE.mcap`: a trace read with the compiled types (task/status by
#                       the trace's own schema, which older traces wrote differently), one HTML page
add_library(ajar_eval_report STATIC report/trace_series.cpp report/trace_page.cpp)
target_include_directories(ajar_eval_report PUBLIC report/include)
target_link_libraries(ajar_eval_report PUBLIC ajar_eval_core PRIVATE ajar_mcap ajar_trace_idl ajar_msgs)
target_link_libraries(ajar_eval_run PRIVATE ajar_eval_report)
target_link_libraries(ajar_eval_cli PRIVATE ajar_eval_report)

#   ajar_eval_perception  `ajar eval perception`: the offline perception campaign (issue 13): the
#                         Kinect frame of each random world rendered without DDS, perception's core
#                         on it, scored against the world's geometry. No PCL in its headers.
#                         Built with the perception part only (AJAR_PARTS may leave it out).
if(TARGET ajar_perception_core)
  add_library(ajar_eval_perception STATIC perception/perception_frame.cpp perception/perception_scoring.cpp
    perception/perception_campaign.cpp perception/perception_tables.cpp perception/perception_cli.cpp)
  target_include_directories(ajar_eval_perception PUBLIC perception/include)
  target_link_libraries(ajar_eval_perception PUBLIC ajar_eval_core ajar_perception_core ajar_sim_core
    PRIVATE CLI11::CLI11 ajar_data_files)
  target_link_libraries(ajar_eval_cli PRIVATE ajar_eval_perception)
  target_compile_definitions(ajar_eval_cli PRIVATE AJAR_EVAL_HAVE_PERCEPTION=1)
endif()
