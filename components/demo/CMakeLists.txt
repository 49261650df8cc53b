# Demo talker/listener: the smallest deployment that shows components talking (tests use them for
# process-to-process exchange and QoS mismatch reporting).
add_executable(ajar_talker talker_main.cpp talker_node.cpp)
target_link_libraries(ajar_talker PRIVATE ajar_runtime)
add_executable(ajar_listener listener_main.cpp listener_node.cpp)
target_link_libraries(ajar_listener PRIVATE ajar_runtime)
