# DDS-Security (issue 16, README "Security (DDS-Security)"): label security. Domains 200-209.
# Each case makes its keys with deployments/secure/make_keys.sh in a temporary folder (openssl).
# The capture cases open an AF_PACKET socket on lo: they need root (or CAP_NET_RAW), as CI has,
# and fail saying so without it.
ajar_add_gtest(security_test SOURCES security_test.cpp LIBS ajar_runtime ajar_msgs LABELS security integration)

# The permissions make_keys.sh grants come from deployments/secure/topics.txt: it must say what
# the nodes' code publishes and reads (topics_from_code.sh), or a secure launch would fail.
add_test(NAME security_topics_match_code
  COMMAND bash -c "diff -u '${CMAKE_SOURCE_DIR}/deployments/secure/topics.txt' <('${CMAKE_SOURCE_DIR}/deployments/secure/topics_from_code.sh' '${CMAKE_SOURCE_DIR}') && echo 'topics.txt matches the nodes (regenerate: deployments/secure/topics_from_code.sh > deployments/secure/topics.txt)'")
set_tests_properties(security_topics_match_code PROPERTIES LABELS "security" TIMEOUT 30)
