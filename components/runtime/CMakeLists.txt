# ajar_runtime: participant and typed endpoints (QoS from XML profiles), component lifecycle,
# Clock (wall or sim), deployment loading, logging. Every node links it.
# ajar_data_files: where the shipped files are, in a checkout or an install (data_files.hpp); no
# DDS, so the cores' command-line tools (sim, eval) use it without the runtime.
add_library(ajar_data_files STATIC src/data_files.cpp)
target_include_directories(ajar_data_files PUBLIC include)

add_library(ajar_runtime STATIC
  src/clock.cpp
  src/config.cpp
  src/log.cpp
  src/participant.cpp
  src/node.cpp
  src/graph.cpp
  src/lockstep_reporter.cpp
  src/standby.cpp
  src/network.cpp
  src/participant_network.cpp
  src/security.cpp)
target_include_directories(ajar_runtime PUBLIC include)
target_link_libraries(ajar_runtime PUBLIC ajar_data_files ajar_msgs ajar_config fastrtps fastcdr spdlog::spdlog
  CLI11::CLI11 Threads::Threads)
