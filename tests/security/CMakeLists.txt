# DDS-Security (issue 16, README "Security (DDS-Security)"): label security. Domains 200-209.
# Each case makes its keys with deployments/secure/make_keys.sh in a temporary folder (openssl).
# The capture cases open an AF_PACKET socket on lo: they need root (or CAP_NET_RAW), as CI has,
# and fail saying so without it.
ajar_add_gtest(security_test SOURCES security_test.cpp LIBS ajar_runtime ajar_msgs LABELS security integration)
add_dependencies(security_test ajar)  # the tools case runs `ajar echo`

# The permissions make_keys.sh grants come from deployments/secure/topics.txt: it must say what
# the nodes' code publishes and reads (topics_from_code.sh), or a secure launch would fail.
add_test(NAME security_topics_match_code
  COMMAND bash -c "diff -u '${CMAKE_SOURCE_DIR}/deployments/secure/topics.txt' <('${CMAKE_SOURCE_DIR}/deployments/secure/topics_from_code.sh' '${CMAKE_SOURCE_DIR}') && echo 'topics.txt matches the nodes (regenerate: deployments/secure/topics_from_code.sh > deployments/secure/topics.txt)'")
set_tests_properties(security_topics_match_code PROPERTIES LABELS "security" TIMEOUT 30)

# The default door with security on (minutes, both cores): with the e2e group, alone on the machine.
if(TARGET ajar_planner AND TARGET ajar_monitor AND TARGET ajar_sim AND TARGET ajar_arm AND TARGET ajar_tactile
   AND TARGET ajar_ft_sensor AND TARGET ajar_camera AND TARGET ajar_perception)
  add_executable(secure_door_e2e_test secure_door_e2e_test.cpp)
  target_link_libraries(secure_door_e2e_test PRIVATE $<BUILD_INTERFACE:ajar_warnings> GTest::gtest GTest::gtest_main)
  set_target_properties(secure_door_e2e_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(secure_door_e2e_test PRIVATE AJAR_SOURCE_DIR_DEFAULT="${CMAKE_SOURCE_DIR}"
    AJAR_BUILD_DIR_DEFAULT="${CMAKE_BINARY_DIR}")
  add_dependencies(secure_door_e2e_test ajar ajar_planner ajar_monitor ajar_sim ajar_arm ajar_tactile ajar_ft_sensor
    ajar_camera ajar_perception)
  gtest_discover_tests(secure_door_e2e_test WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    PROPERTIES RESOURCE_LOCK ajar_e2e TIMEOUT 1200 LABELS e2e DISCOVERY_TIMEOUT 30)
endif()
