# components/bridge: the bus over the Foxglove WebSocket protocol (`ajar bridge`, component kind
# `bridge`). websocketpp and standalone asio from Debian (libwebsocketpp-dev, libasio-dev),
# jsoncpp for the protocol's JSON.
find_path(WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp)
find_path(ASIO_INCLUDE_DIR asio.hpp)
if(NOT WEBSOCKETPP_INCLUDE_DIR OR NOT ASIO_INCLUDE_DIR)
  message(FATAL_ERROR "the bridge needs websocketpp and asio: apt-get install libwebsocketpp-dev libasio-dev "
                      "(deployments/install-deps.sh), or leave `bridge` out of AJAR_PARTS")
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(JSONCPP REQUIRED IMPORTED_TARGET jsoncpp)
find_package(Threads REQUIRED)

#   ajar_bridge_protocol  Foxglove WebSocket v1 messages and the publish policy (no network, no DDS)
add_library(ajar_bridge_protocol STATIC src/protocol.cpp src/publish_policy.cpp)
target_include_directories(ajar_bridge_protocol PUBLIC include)
target_link_libraries(ajar_bridge_protocol PUBLIC ajar_trace_qos PRIVATE PkgConfig::JSONCPP)
# Also as a directory of its own (not only through the imported target): tests/fuzz compiles these
# sources again with the target's INCLUDE_DIRECTORIES.
target_include_directories(ajar_bridge_protocol PRIVATE ${JSONCPP_INCLUDE_DIRS})

#   ajar_bridge_views     camera/frame and door/observation as foxglove::RawImage, PointCloud, SceneUpdate
add_library(ajar_bridge_views STATIC src/views.cpp)
target_include_directories(ajar_bridge_views PUBLIC include)
target_link_libraries(ajar_bridge_views PRIVATE ajar_msgs)

#   ajar_bridge_core      the server: DDS discovery and raw readers (trace) + websocketpp
add_library(ajar_bridge_core STATIC src/bridge.cpp src/client_messages.cpp src/options.cpp)
target_include_directories(ajar_bridge_core PUBLIC include)
target_include_directories(ajar_bridge_core SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR} ${ASIO_INCLUDE_DIR})
target_link_libraries(ajar_bridge_core PUBLIC ajar_bridge_protocol ajar_runtime ajar_config
                      PRIVATE ajar_bridge_views ajar_trace_dds Threads::Threads)

#   ajar_bridge           component kind `bridge`
add_executable(ajar_bridge node/bridge_node.cpp node/main.cpp)
target_link_libraries(ajar_bridge PRIVATE ajar_bridge_core)

#   ajar_bridge_cli       `ajar bridge`
add_library(ajar_bridge_cli STATIC cli/verbs.cpp)
target_link_libraries(ajar_bridge_cli PUBLIC ajar_bridge_core CLI11::CLI11)
