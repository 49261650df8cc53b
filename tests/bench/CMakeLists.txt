# benchmarks

# --- sensor drivers: tactile and ft_sensor (issue 3) ---------------------------------------
# build/bin/bench_ft_filters: F/T chain samples/s on one core (target >= 1e6).
# build/bin/bench_tactile_features: tactile frames/s (target >= 50,000).
if(TARGET ajar_ft_sensor_core)  # absent when AJAR_PARTS leaves ft_sensor out
  add_executable(bench_ft_filters bench_ft_filters.cpp)
  target_link_libraries(bench_ft_filters PRIVATE ajar_ft_sensor_core)
endif()
if(TARGET ajar_tactile_core)
  add_executable(bench_tactile_features bench_tactile_features.cpp)
  target_link_libraries(bench_tactile_features PRIVATE ajar_tactile_core)
endif()

# --- arm driver (issue 7) ------------------------------------------------------------------
# build/bin/bench_arm_control [robot.pbtxt]: control step (gravity + EPC) and IK times.
if(TARGET ajar_arm_core)
  add_executable(bench_arm_control bench_arm_control.cpp)
  target_link_libraries(bench_arm_control PRIVATE ajar_arm_core)
endif()

# --- emulated world (issue 6) ----------------------------------------------------------------
# build/bin/bench_sim [--seconds S] [--answerer]: real-time factor of the world alone and of
# lockstep with the arm driver (ajar_arm) in its own process, Kinect off and 30 Hz, with the load
# average (run from the source root).
if(TARGET ajar_sim AND TARGET ajar_arm)
  add_executable(bench_sim bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE ajar_sim_core ajar_runtime ajar_msgs)
  add_dependencies(bench_sim ajar_sim ajar_arm)
endif()

# --- traces (issue 5) ------------------------------------------------------------------------
# build/bin/bench_trace [--seconds S]: record (McapWriter) and replay (Player at --rate 0 onto
# DDS, a reader on every topic) throughput, MB/s and msg/s, for compression none, lz4, zstd.
if(TARGET ajar_trace_dds)
  add_executable(bench_trace bench_trace.cpp)
  target_link_libraries(bench_trace PRIVATE ajar_trace_dds ajar_msgs)
endif()

# --- perception (issue 4) --------------------------------------------------------------------
# build/bin/bench_perception_recognition [--kb FILE]: seed 002 Table I (VFH / CVFH recognition
# rate and time per frame) on held-apart synthetic views. build/bin/bench_perception_pipeline
# [--kb FILE]: the whole pipeline per 640x480 frame on one core (target median < 30 ms).
if(TARGET ajar_perception_core)
  foreach(b recognition pipeline)
    add_executable(bench_perception_${b} bench_perception_${b}.cpp)
    target_link_libraries(bench_perception_${b} PRIVATE ajar_perception_core ajar_config)
  endforeach()
endif()

# --- camera driver (issue 3) -----------------------------------------------------------------
# build/bin/bench_camera_frame_latency [--frames N] [--domain D]: camera/frame latency p50/p99,
# process to process at 30 Hz, zero-copy (data sharing, loans) vs SHM and UDP copies, and the
# ratio (target zero-copy p99 < 0.5 ms; run from the source root; domains kBenchCameraFirst.. in tests/support/domains.hpp).
if(TARGET ajar_camera_core)
  add_executable(bench_camera_frame_latency bench_camera_frame_latency.cpp)
  target_link_libraries(bench_camera_frame_latency PRIVATE ajar_runtime ajar_msgs)
endif()

# --- side by side (issue 18) -----------------------------------------------------------------
# build/bin/bench_wrench_latency [--samples N] [--rounds R] [--json FILE]: ft/wrench at 1 kHz
# between two processes, ajar's runtime vs raw Fast DDS vs Cyclone DDS, UDP and shared memory,
# with a control (raw Fast DDS twice) and the floor (a pipe, no middleware): p50/p99/max, lost
# samples, CPU per sample and the ratios (run from the source root; domains kBenchWrenchFirst.. in
# tests/support/domains.hpp; --rt 20 for SCHED_FIFO). tests/bench/run.sh runs every benchmark.
if(TARGET ajar_cyclone_ros2_types)  # tests/integration's Cyclone DDS IDL types
  find_package(CycloneDDS REQUIRED)  # its imported target is local to the directory that finds it
  add_executable(bench_wrench_latency bench_wrench_latency.cpp wrench/reader_process.cpp wrench/fastdds_stacks.cpp wrench/cyclone_stack.cpp
    wrench/floor_stack.cpp)
  target_link_libraries(bench_wrench_latency PRIVATE ajar_runtime ajar_msgs ajar_cyclone_ros2_types CycloneDDS::ddsc)
  # Smoke case (label bench): every path delivers (at least half its samples) in one short round.
  add_test(NAME bench_wrench_latency_smoke
    COMMAND bench_wrench_latency --samples 300 --rounds 1 --source-root ${CMAKE_SOURCE_DIR})
  set_tests_properties(bench_wrench_latency_smoke PROPERTIES LABELS bench TIMEOUT 120)
endif()

# --- the default deployment as a whole (issue 18) --------------------------------------------
# build/bin/bench_control_loop [--seconds S] [--json FILE]: deployments/sim.pbtxt on wall time
# through `ajar launch`; the control loop (raw F/T -> ft_sensor -> planner -> arm torque command)
# p50/p99 and the arm's EPC period jitter and missed periods at 1 kHz, from the bus (DDS source
# timestamps). tests/bench/bench_deployment_resources.py [--seconds S] [--json FILE]: peak RSS and
# CPU share of every component during the default opening (sim.pbtxt as it is, /proc).
# Domains kBenchControlLoop and kBenchDeploymentResources in tests/support/domains.hpp. Smoke cases
# run a whole deployment (8 processes): labels bench and e2e, serialised with the e2e cases.
set(ajar_deployment_binaries ajar ajar_sim ajar_arm ajar_tactile ajar_ft_sensor ajar_camera ajar_perception
    ajar_planner ajar_monitor)
set(ajar_deployment_built TRUE)
foreach(t ${ajar_deployment_binaries})
  if(NOT TARGET ${t})
    set(ajar_deployment_built FALSE)
  endif()
endforeach()
if(ajar_deployment_built)
  add_executable(bench_control_loop bench_control_loop.cpp control_loop/analysis.cpp control_loop/wall_launch.cpp
    control_loop/process_stats.cpp)
  target_link_libraries(bench_control_loop PRIVATE ajar_runtime ajar_msgs)
  add_dependencies(bench_control_loop ${ajar_deployment_binaries})
  # Its rules (which step and torque a raw sample is traced to, what a missed period is) on hand-made records.
  ajar_add_gtest(bench_control_loop_analysis_test SOURCES control_loop/analysis_test.cpp control_loop/analysis.cpp
    LABELS unit)
  add_test(NAME bench_control_loop_smoke
    COMMAND bench_control_loop --seconds 5 --warmup 1 --smoke --source-root ${CMAKE_SOURCE_DIR})
  add_test(NAME bench_deployment_resources_smoke
    COMMAND python3 ${CMAKE_SOURCE_DIR}/tests/bench/bench_deployment_resources.py --seconds 20 --smoke
            --source-root ${CMAKE_SOURCE_DIR} --ajar $<TARGET_FILE:ajar>)
  set_tests_properties(bench_control_loop_smoke bench_deployment_resources_smoke
    PROPERTIES LABELS "bench;e2e" RESOURCE_LOCK ajar_e2e TIMEOUT 400)
endif()

# --- soak (issue 16) -------------------------------------------------------------------------
# build/bin/bench_soak [--seconds 600] [--warmup 120] [--json build/soak.json]: deployments/sim.pbtxt
# through `ajar launch` for the warm-up plus --seconds of wall time: reliable samples written vs
# received (a KEEP_ALL observer in the lockstep), every component's RSS, open descriptors and
# threads from /proc, every topic's rate per sim second (run from the source root; domains kSoak,
# kSoakSmoke in tests/support/domains.hpp). README "Soak".
set(ajar_soak_binaries ajar ajar_sim ajar_arm ajar_tactile ajar_ft_sensor ajar_camera ajar_perception ajar_planner
    ajar_monitor)
set(ajar_soak_built TRUE)
foreach(t ajar_eval_observer ${ajar_soak_binaries})
  if(NOT TARGET ${t})
    set(ajar_soak_built FALSE)
  endif()
endforeach()
if(ajar_soak_built)
  add_executable(bench_soak soak/soak_main.cpp)
  target_link_libraries(bench_soak PRIVATE ajar_eval_observer ajar_runtime ajar_msgs CLI11::CLI11)
  add_dependencies(bench_soak ${ajar_soak_binaries})
  # Smoke (labels bench and e2e): the whole deployment for 20 s + 40 s of wall time; asserts no
  # reliable sample lost, the sensors' rates and that every component was measured (not the
  # memory: a minute is warm-up). Both cores for a minute: in tests/run.sh's serial e2e stage.
  add_test(NAME bench_soak_smoke
    COMMAND bench_soak --smoke --warmup 20 --seconds 40 --interval 2
            --bin-dir ${CMAKE_BINARY_DIR}/bin --json ${CMAKE_BINARY_DIR}/soak_smoke.json
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(bench_soak_smoke PROPERTIES LABELS "bench;e2e" TIMEOUT 300 RESOURCE_LOCK ajar_e2e)
  # The count itself: a sample a reader never saw is counted lost, none when all arrived.
  ajar_add_gtest(soak_count_test SOURCES soak/soak_count_test.cpp LIBS ajar_runtime ajar_msgs LABELS integration bench)
endif()
