# Integration tests: components as separate processes over DDS, each on its own domains, all named
# in tests/support/domains.hpp (deployment files under data/ checked by domains_registry_test).
# Append your part's block below.

# --- foundation (runtime, launch, interop) -------------------------------------------------
ajar_add_gtest(foundation_launch_test SOURCES foundation_launch_test.cpp LABELS integration)
add_dependencies(foundation_launch_test ajar ajar_talker ajar_listener)

# `ajar echo` prints a live sample as `ajar trace cat` prints it recorded (kCliEchoDecode), and
# refuses a type without a schema (kCliEchoUnknownType).
if(TARGET ajar_trace_cli)
  ajar_add_gtest(cli_echo_test SOURCES cli_echo_test.cpp LIBS ajar_trace_cli ajar_msgs LABELS integration cli trace)
  add_dependencies(cli_echo_test ajar)
endif()

find_package(CycloneDDS REQUIRED)
idlc_generate(TARGET ajar_cyclone_ros2_types FILES cyclone/ros2_wrench_stamped.idl)
ajar_add_gtest(cyclone_interop_test SOURCES cyclone_interop_test.cpp
  LIBS ajar_runtime ajar_cyclone_ros2_types CycloneDDS::ddsc LABELS integration)

# --- arm driver (issue 7) ------------------------------------------------------------------
# The driver process against this test playing the device and the planner (kArmNode).
if(TARGET ajar_arm)
  ajar_add_gtest(arm_node_test SOURCES arm_node_test.cpp LIBS ajar_runtime ajar_msgs LABELS integration arm)
  add_dependencies(arm_node_test ajar_arm)
endif()
if(TARGET ajar_arm AND TARGET ajar_sim)
  # Closed loop with the MuJoCo world in lockstep (kArmSimClosedLoop).
  ajar_add_gtest(arm_sim_closed_loop_test SOURCES arm_sim_closed_loop_test.cpp LIBS ajar_runtime ajar_msgs
    LABELS integration arm sim)
  add_dependencies(arm_sim_closed_loop_test ajar_arm ajar_sim)
endif()

# --- emulated world (issue 6) ----------------------------------------------------------------
# build/bin/ajar_sim in lockstep against this test playing the arm driver (kSimLockstep).
if(TARGET ajar_sim)
  ajar_add_gtest(sim_lockstep_test SOURCES sim_lockstep_test.cpp LIBS ajar_runtime ajar_msgs ajar_sim_core
    LABELS integration sim)
  add_dependencies(sim_lockstep_test ajar_sim)
endif()

# --- camera (sensor-drivers issue 3) ---------------------------------------------------------
if(TARGET ajar_camera)
  ajar_add_gtest(camera_pipeline_test SOURCES camera_pipeline_test.cpp
    LIBS ajar_camera_core ajar_runtime LABELS integration camera)
  add_dependencies(camera_pipeline_test ajar_camera)
  ajar_add_gtest(camera_hardware_test SOURCES camera_hardware_test.cpp LABELS integration camera)
  add_dependencies(camera_hardware_test ajar_camera)
endif()

# --- traces (issue 5): see trace_tests.cmake ---
include(${CMAKE_CURRENT_SOURCE_DIR}/trace_tests.cmake)

# --- planner, monitor, end to end (issue 7) ------------------------------------------------
# Node tests: the node binary as a separate process, this test playing its peers.
if(TARGET ajar_planner)
  ajar_add_gtest(planner_node_test SOURCES planner_node_test.cpp LIBS ajar_runtime ajar_msgs
    LABELS integration planner)
  add_dependencies(planner_node_test ajar_planner)
endif()
if(TARGET ajar_runtime)
  ajar_add_gtest(runtime_lockstep_test SOURCES runtime_lockstep_test.cpp LIBS ajar_runtime ajar_msgs
    LABELS integration runtime)
  ajar_add_gtest(runtime_reader_test SOURCES runtime_reader_test.cpp LIBS ajar_runtime ajar_msgs
    LABELS integration runtime)
  ajar_add_gtest(runtime_data_sharing_test SOURCES runtime_data_sharing_test.cpp LIBS ajar_runtime ajar_msgs
    LABELS integration runtime)
endif()
if(TARGET ajar_monitor)
  ajar_add_gtest(monitor_node_test SOURCES monitor_node_test.cpp LIBS ajar_runtime ajar_msgs
    LABELS integration monitor)
  add_dependencies(monitor_node_test ajar_monitor)
endif()
if(TARGET ajar_planner_node AND TARGET ajar_monitor_node)
  # The typed planner-monitor contract, converted in memory (no DDS).
  ajar_add_gtest(task_contract_test SOURCES task_contract_test.cpp LIBS ajar_planner_node ajar_monitor_node
    LABELS integration planner monitor)
endif()

# --- tactile and ft_sensor drivers (sensor-drivers issue 3) -----------------------------------
# Each test starts the driver binary as a separate process with a deployment under data/.
if(TARGET ajar_tactile)
  ajar_add_gtest(tactile_driver_test SOURCES tactile_driver_test.cpp LIBS ajar_runtime ajar_msgs
    LABELS integration tactile)
  add_dependencies(tactile_driver_test ajar_tactile)
endif()
if(TARGET ajar_ft_sensor)
  ajar_add_gtest(ft_sensor_driver_test SOURCES ft_sensor_driver_test.cpp LIBS ajar_runtime ajar_msgs
    LABELS integration ft_sensor)
  add_dependencies(ft_sensor_driver_test ajar_ft_sensor)
endif()
# The F/T hardware path (issue 17): the driver with source SOURCE_HARDWARE against the emulated
# ATI Net F/T box on loopback UDP (kNetFtValues, kNetFtLossy, kNetFtSilent).
if(TARGET ajar_ft_sensor AND TARGET ajar_netft_emulator)
  ajar_add_gtest(netft_hardware_test SOURCES netft_hardware_test.cpp LIBS ajar_runtime ajar_msgs
    LABELS integration ft_sensor)
  add_dependencies(netft_hardware_test ajar_ft_sensor ajar_netft_emulator)
endif()

# --- perception (issue 4) ------------------------------------------------------------------
# build/bin/ajar_perception against this test playing the camera and the task (kPerceptionNode).
if(TARGET ajar_perception)
  ajar_add_gtest(perception_node_test SOURCES perception_node_test.cpp
    LIBS ajar_perception_core ajar_runtime ajar_msgs LABELS integration perception)
  add_dependencies(perception_node_test ajar_perception)
endif()

# End to end: `ajar launch` of world + drivers + planner + monitor per world (kE2eFirst...), one
# CTest test per world and strategy, serialised by a resource lock (each uses the whole machine).
if(TARGET ajar_eval_observer AND TARGET ajar_planner AND TARGET ajar_monitor AND TARGET ajar_sim AND TARGET ajar_arm AND TARGET ajar_tactile
   AND TARGET ajar_ft_sensor AND TARGET ajar_camera AND TARGET ajar_perception)
  # The recognition strategy's knowledge base for the knob case, made at build time by `ajar kb build`.
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/kb/e2e_handles.pb
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/kb
    COMMAND ${CMAKE_BINARY_DIR}/bin/ajar kb build -o ${CMAKE_BINARY_DIR}/kb/e2e_handles.pb > ${CMAKE_BINARY_DIR}/kb/e2e_handles.log
    DEPENDS ajar COMMENT "ajar kb build: the e2e knob case's knowledge base" VERBATIM)
  add_custom_target(e2e_knowledge_base DEPENDS ${CMAKE_BINARY_DIR}/kb/e2e_handles.pb)
  add_executable(e2e_door_test e2e_door_test.cpp)
  target_link_libraries(e2e_door_test PRIVATE ajar_runtime ajar_msgs ajar_eval_observer ajar_sim_observed_door GTest::gtest GTest::gtest_main Threads::Threads)
  set_target_properties(e2e_door_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(e2e_door_test PRIVATE AJAR_SOURCE_DIR_DEFAULT="${CMAKE_SOURCE_DIR}"
    AJAR_BUILD_DIR_DEFAULT="${CMAKE_BINARY_DIR}")
  add_dependencies(e2e_door_test ajar ajar_planner ajar_monitor ajar_sim ajar_arm ajar_tactile ajar_ft_sensor
    ajar_camera ajar_perception e2e_knowledge_base)
  gtest_discover_tests(e2e_door_test NO_PRETTY_VALUES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    PROPERTIES RESOURCE_LOCK ajar_e2e TIMEOUT 900 LABELS e2e DISCOVERY_TIMEOUT 30)
endif()

# --- lockstep (issue 10): kLockstep* (tests/support/domains.hpp) --------------------------------
# deployments/sim.pbtxt (the README's first command) twice, once under stress-ng: it runs to the
# planner's verdict, and both runs show the same phases and events at the same sim times. (A
# third run of it as a CTest case of its own, sim_deployment_runs_to_a_verdict, was folded into
# the first run here on 2026-12-21: four minutes of every CI run for nothing more.)
if(TARGET ajar_eval_observer AND TARGET ajar_planner AND TARGET ajar_monitor AND TARGET ajar_sim AND TARGET ajar_arm AND TARGET ajar_tactile
   AND TARGET ajar_ft_sensor AND TARGET ajar_camera AND TARGET ajar_perception)
  add_executable(lockstep_determinism_test lockstep_determinism_test.cpp)
  target_link_libraries(lockstep_determinism_test PRIVATE ajar_runtime ajar_msgs ajar_eval_observer GTest::gtest GTest::gtest_main
    Threads::Threads)
  set_target_properties(lockstep_determinism_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(lockstep_determinism_test PRIVATE AJAR_SOURCE_DIR_DEFAULT="${CMAKE_SOURCE_DIR}"
    AJAR_BUILD_DIR_DEFAULT="${CMAKE_BINARY_DIR}")
  add_dependencies(lockstep_determinism_test ajar ajar_planner ajar_monitor ajar_sim ajar_arm ajar_tactile
    ajar_ft_sensor ajar_camera ajar_perception)
  gtest_discover_tests(lockstep_determinism_test WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    PROPERTIES RESOURCE_LOCK ajar_e2e TIMEOUT 1500 LABELS "e2e;lockstep" DISCOVERY_TIMEOUT 30)
endif()

# --- ajar eval (issue 12): kEvalDeterminism* (tests/support/domains.hpp) ------------------------
# Two eval runs of two worlds through the real deployment (minutes): with the e2e group, alone on
# the machine (resource lock ajar_e2e).
if(TARGET ajar_eval_core AND TARGET ajar_planner AND TARGET ajar_monitor AND TARGET ajar_sim AND TARGET ajar_arm
   AND TARGET ajar_tactile AND TARGET ajar_ft_sensor AND TARGET ajar_camera AND TARGET ajar_perception)
  add_executable(eval_determinism_test eval_determinism_test.cpp)
  target_link_libraries(eval_determinism_test PRIVATE ajar_eval_core GTest::gtest GTest::gtest_main Threads::Threads)
  set_target_properties(eval_determinism_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(eval_determinism_test PRIVATE AJAR_SOURCE_DIR_DEFAULT="${CMAKE_SOURCE_DIR}"
    AJAR_BUILD_DIR_DEFAULT="${CMAKE_BINARY_DIR}")
  add_dependencies(eval_determinism_test ajar ajar_planner ajar_monitor ajar_sim ajar_arm ajar_tactile
    ajar_ft_sensor ajar_camera ajar_perception)
  gtest_discover_tests(eval_determinism_test WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    PROPERTIES RESOURCE_LOCK ajar_e2e TIMEOUT 1000 LABELS "e2e;eval" DISCOVERY_TIMEOUT 30)
endif()

# --- SOURCE_REPLAY through `ajar launch` (issue 15): kReplayLaunch, data/replay_launch.pbtxt --------
if(TARGET ajar_tactile AND TARGET ajar_ft_sensor AND TARGET ajar_play)
  ajar_add_gtest(replay_launch_test SOURCES replay_launch_test.cpp LIBS ajar_runtime ajar_msgs
    LABELS integration trace)
  add_dependencies(replay_launch_test ajar ajar_tactile ajar_ft_sensor ajar_play)
endif()

# --- many machines (issue 15): kDistributed* (tests/support/domains.hpp) -----------------------
# deployments/multi_host.pbtxt on three hosts made as network namespaces (netns_hosts.sh; needs
# root), over simple discovery and over a Discovery Server without multicast. Each keeps both
# cores busy for 2-3 minutes: with the e2e group, alone on the machine (resource lock ajar_e2e).
if(TARGET ajar_eval_observer AND TARGET ajar_planner AND TARGET ajar_monitor AND TARGET ajar_sim AND TARGET ajar_arm
   AND TARGET ajar_tactile AND TARGET ajar_ft_sensor AND TARGET ajar_camera AND TARGET ajar_perception)
  add_executable(distributed_door_test distributed_door_test.cpp)
  target_link_libraries(distributed_door_test PRIVATE ajar_runtime ajar_msgs ajar_eval_observer GTest::gtest
    GTest::gtest_main Threads::Threads)
  set_target_properties(distributed_door_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(distributed_door_test PRIVATE AJAR_SOURCE_DIR_DEFAULT="${CMAKE_SOURCE_DIR}"
    AJAR_BUILD_DIR_DEFAULT="${CMAKE_BINARY_DIR}")
  add_dependencies(distributed_door_test ajar ajar_talker ajar_listener ajar_planner ajar_monitor ajar_sim ajar_arm ajar_tactile
    ajar_ft_sensor ajar_camera ajar_perception)
  # One add_test per case, not gtest_discover_tests: that writes a list of LABELS unquoted into
  # its generated file (CMake 3.25), and every label after the first is lost.
  foreach(case SimpleDiscovery DiscoveryServerWithoutMulticast)
    add_test(NAME Distributed.${case} COMMAND distributed_door_test --gtest_filter=Distributed.${case}
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(Distributed.${case} PROPERTIES RESOURCE_LOCK ajar_e2e TIMEOUT 600 LABELS "e2e;distributed")
  endforeach()
  # Seconds, not minutes: with the other integration tests.
  foreach(case TwoHostsOverADiscoveryServerEndTogether TwoHostsOverSimpleDiscoveryEndTogether)
    add_test(NAME Distributed.${case} COMMAND distributed_door_test --gtest_filter=Distributed.${case}
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(Distributed.${case} PROPERTIES TIMEOUT 120 LABELS "integration;distributed")
  endforeach()
endif()

# --- a network cut between hosts (issue 15): kNetworkCut (network_cut_test.cpp) ----------------
# arm_pc's link cut for 5 s mid-pull, three hosts as network namespaces (root): about a minute
# and a half of both cores, with the e2e group alone on the machine (resource lock ajar_e2e).
if(TARGET ajar_eval_observer AND TARGET ajar_planner AND TARGET ajar_monitor AND TARGET ajar_sim AND TARGET ajar_arm
   AND TARGET ajar_tactile AND TARGET ajar_ft_sensor)
  add_executable(network_cut_test network_cut_test.cpp)
  target_link_libraries(network_cut_test PRIVATE ajar_runtime ajar_msgs ajar_eval_observer ajar_sim_observed_door
    GTest::gtest GTest::gtest_main Threads::Threads)
  set_target_properties(network_cut_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(network_cut_test PRIVATE AJAR_SOURCE_DIR_DEFAULT="${CMAKE_SOURCE_DIR}"
    AJAR_BUILD_DIR_DEFAULT="${CMAKE_BINARY_DIR}")
  add_dependencies(network_cut_test ajar ajar_planner ajar_monitor ajar_sim ajar_arm ajar_tactile ajar_ft_sensor)
  add_test(NAME NetworkCut.ArmPcCutMidPull
    COMMAND network_cut_test --gtest_filter=NetworkCut.TheArmPcCutMidPullHoldsAndTheTaskResumesWhenTheLinkReturns
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(NetworkCut.ArmPcCutMidPull PROPERTIES RESOURCE_LOCK ajar_e2e TIMEOUT 700
    LABELS "e2e;distributed;faults")
endif()

# --- faults (issue 15): kFaultKill* (tests/support/domains.hpp) ---------------------------------
# kill -9 of a component mid-task through `ajar launch` (fault_kill_test.cpp): one CTest case per
# component killed, with the e2e group alone on the machine (resource lock ajar_e2e). The Kinect
# is off (perception played by the test), so each case takes about a minute, not several.
if(TARGET ajar_eval_observer AND TARGET ajar_planner AND TARGET ajar_monitor AND TARGET ajar_sim AND TARGET ajar_arm
   AND TARGET ajar_tactile AND TARGET ajar_ft_sensor)
  add_executable(fault_kill_test fault_kill_test.cpp)
  target_link_libraries(fault_kill_test PRIVATE ajar_runtime ajar_msgs ajar_eval_observer ajar_sim_observed_door
    GTest::gtest GTest::gtest_main Threads::Threads)
  set_target_properties(fault_kill_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(fault_kill_test PRIVATE AJAR_SOURCE_DIR_DEFAULT="${CMAKE_SOURCE_DIR}"
    AJAR_BUILD_DIR_DEFAULT="${CMAKE_BINARY_DIR}")
  add_dependencies(fault_kill_test ajar ajar_planner ajar_monitor ajar_sim ajar_arm ajar_tactile ajar_ft_sensor)
  # add_test per case: gtest_discover_tests keeps only the first of several LABELS (see above).
  foreach(component ft_sensor planner)
    add_test(NAME Faults.Kill.${component} COMMAND fault_kill_test --gtest_filter=Kill/FaultKillTest.*/${component}
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(Faults.Kill.${component} PROPERTIES RESOURCE_LOCK ajar_e2e TIMEOUT 600 LABELS "e2e;faults")
  endforeach()
endif()

# --- swapping components and standby drivers (issue 15): domains 220-221 (swap_standby_test.cpp)
# A standby F/T driver taking over from a killed primary, and `ajar swap` of perception strategies
# mid-task: one door opening each, with the e2e group (resource lock ajar_e2e).
if(TARGET ajar_eval_observer AND TARGET ajar_planner AND TARGET ajar_monitor AND TARGET ajar_sim AND TARGET ajar_arm
   AND TARGET ajar_tactile AND TARGET ajar_ft_sensor AND TARGET ajar_camera AND TARGET ajar_perception)
  add_executable(swap_standby_test swap_standby_test.cpp)
  target_link_libraries(swap_standby_test PRIVATE ajar_runtime ajar_msgs ajar_eval_observer ajar_sim_observed_door
    GTest::gtest GTest::gtest_main Threads::Threads)
  set_target_properties(swap_standby_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(swap_standby_test PRIVATE AJAR_SOURCE_DIR_DEFAULT="${CMAKE_SOURCE_DIR}"
    AJAR_BUILD_DIR_DEFAULT="${CMAKE_BINARY_DIR}")
  add_dependencies(swap_standby_test ajar ajar_planner ajar_monitor ajar_sim ajar_arm ajar_tactile ajar_ft_sensor
    ajar_camera ajar_perception)
  foreach(name Standby.TheFtSensorKilledMidPullItsStandbyTakesOverAndTheDoorOpens Swap.PerceptionSwappedMidTaskTheDoorStillOpens)
    add_test(NAME ${name} COMMAND swap_standby_test --gtest_filter=${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES RESOURCE_LOCK ajar_e2e TIMEOUT 900 LABELS "e2e;swap")
  endforeach()
endif()

# A standby of the tactile driver (standby_tactile_test.cpp, kStandbyTactile): its outputs bound to
# "sensor_owned" in the deployment; one door opening, with the e2e group.
if(TARGET ajar_eval_observer AND TARGET ajar_planner AND TARGET ajar_monitor AND TARGET ajar_sim AND TARGET ajar_arm
   AND TARGET ajar_tactile AND TARGET ajar_ft_sensor)
  add_executable(standby_tactile_test standby_tactile_test.cpp)
  target_link_libraries(standby_tactile_test PRIVATE ajar_runtime ajar_msgs ajar_eval_observer ajar_sim_observed_door
    GTest::gtest GTest::gtest_main Threads::Threads)
  set_target_properties(standby_tactile_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(standby_tactile_test PRIVATE AJAR_SOURCE_DIR_DEFAULT="${CMAKE_SOURCE_DIR}"
    AJAR_BUILD_DIR_DEFAULT="${CMAKE_BINARY_DIR}")
  add_dependencies(standby_tactile_test ajar ajar_planner ajar_monitor ajar_sim ajar_arm ajar_tactile ajar_ft_sensor)
  add_test(NAME Standby.TheTactileDriverKilledMidPullItsStandbyTakesOverAndTheDoorOpens
    COMMAND standby_tactile_test --gtest_filter=Standby.TheTactileDriverKilledMidPullItsStandbyTakesOverAndTheDoorOpens
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Standby.TheTactileDriverKilledMidPullItsStandbyTakesOverAndTheDoorOpens PROPERTIES
    RESOURCE_LOCK ajar_e2e TIMEOUT 900 LABELS "e2e;swap")
endif()

# --- restart policy of `ajar launch` (issue 15): kLaunchRestart; seconds, with the integration tests.
if(TARGET ajar_talker)
  ajar_add_gtest(launch_restart_test SOURCES launch_restart_test.cpp LABELS integration)
  add_dependencies(launch_restart_test ajar ajar_talker)
endif()

# --- Foxglove bridge (issue 17): kBridgeLive, kBridgeRefusal, data/bridge_live.pbtxt ---------------
# A Foxglove client (npm @foxglove/ws-protocol, bridge_npm/) against the bridge during a run of the
# F/T driver on a shipped trace: channels, decoded samples and views, bad input, a refused arm
# command, a goal; and the real planner taking a goal published from the client.
if(TARGET ajar_bridge AND TARGET ajar_ft_sensor AND TARGET ajar_play AND TARGET ajar_planner)
  ajar_add_gtest(bridge_foxglove_test SOURCES bridge_foxglove_test.cpp LIBS ajar_runtime ajar_msgs
    LABELS integration bridge)
  add_dependencies(bridge_foxglove_test ajar ajar_bridge ajar_ft_sensor ajar_play ajar_planner)
endif()
