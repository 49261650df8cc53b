# components/trace: MCAP traces of the DDS bus.
#   ajar_mcap          MCAP writer/reader (no DDS): chunks, zstd/lz4, CRC, indexes, recovery
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(ZLIB REQUIRED)
find_package(yaml-cpp REQUIRED)  # Debian's libyaml-cpp-dev: the offered QoS YAML of a channel

add_library(ajar_mcap STATIC
  src/crc32.cpp
  src/byte_io.cpp
  src/records_io.cpp
  src/compression.cpp
  src/mcap_writer.cpp
  src/reader_common.cpp
  src/reader_scan.cpp
  src/mcap_reader.cpp
  src/message_cursor.cpp
  src/mcap_check.cpp)
target_include_directories(ajar_mcap PUBLIC include)
target_link_libraries(ajar_mcap PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 ZLIB::ZLIB)

#   ajar_trace_idl     IDL parser and CDR decoder (no DDS): decode samples from a trace's schema;
#                      the JSON line of a sample `ajar trace cat` and `ajar echo` both print
add_library(ajar_trace_idl STATIC src/idl_parser.cpp src/idl_schema.cpp src/cdr_decoder.cpp src/sample_json.cpp)
target_include_directories(ajar_trace_idl PUBLIC include)

#   ajar_trace_schemas the self-contained IDL of every type in idl/msg, generated at build time
# The IDL list is read from idl/CMakeLists.txt's <pkg>_IDL variables, so a type added there is
# picked up here without a second list.
add_executable(ajar_trace_schema_bundle tools/schema_bundle.cpp)
target_link_libraries(ajar_trace_schema_bundle PRIVATE ajar_trace_idl)
set(_idl_root ${PROJECT_SOURCE_DIR}/idl/msg)
get_directory_property(_idl_vars DIRECTORY ${PROJECT_SOURCE_DIR}/idl VARIABLES)
list(FILTER _idl_vars INCLUDE REGEX "^[a-z0-9_]+_IDL$")
set(_idl_rel)
set(_idl_abs)
foreach(_var IN LISTS _idl_vars)
  string(REGEX REPLACE "_IDL$" "" _pkg ${_var})
  get_directory_property(_types DIRECTORY ${PROJECT_SOURCE_DIR}/idl DEFINITION ${_var})
  foreach(_type IN LISTS _types)
    list(APPEND _idl_rel ${_pkg}/${_type}.idl)
    list(APPEND _idl_abs ${_idl_root}/${_pkg}/${_type}.idl)
  endforeach()
endforeach()
set(_schemas_cpp ${CMAKE_CURRENT_BINARY_DIR}/gen/known_schemas.cpp)
add_custom_command(OUTPUT ${_schemas_cpp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/gen
  COMMAND ajar_trace_schema_bundle --root ${_idl_root} --out ${_schemas_cpp} ${_idl_rel}
  DEPENDS ajar_trace_schema_bundle ${_idl_abs}
  COMMENT "schema table from idl/msg"
  VERBATIM)
add_library(ajar_trace_schemas STATIC src/schemas.cpp ${_schemas_cpp})
target_include_directories(ajar_trace_schemas PUBLIC include)

#   ajar_trace_qos     offered QoS <-> rosbag2 offered_qos_profiles YAML, topic names (no DDS)
add_library(ajar_trace_qos STATIC src/qos_yaml.cpp src/topic_names.cpp)
target_include_directories(ajar_trace_qos PUBLIC include)
target_link_libraries(ajar_trace_qos PRIVATE yaml-cpp)

#   ajar_trace_dds     Recorder and Player on Fast DDS (generic CDR payload type, raw readers the
#                      Foxglove bridge shares)
add_library(ajar_trace_dds STATIC dds/raw_type.cpp dds/raw_reader.cpp dds/recorder.cpp dds/player.cpp)
target_include_directories(ajar_trace_dds PUBLIC include)
target_link_libraries(ajar_trace_dds PUBLIC ajar_mcap ajar_trace_qos ajar_trace_schemas ajar_trace_idl ajar_runtime)

#   ajar_trace_cli     `ajar record`, `ajar play`, `ajar trace info|cat|check`
add_library(ajar_trace_cli STATIC cli/verbs.cpp cli/inspect.cpp)
target_link_libraries(ajar_trace_cli PUBLIC ajar_trace_dds CLI11::CLI11)

#   ajar_play          component kind `play` (and the replay emulator of drivers with source REPLAY)
add_executable(ajar_play node/play_node.cpp node/main.cpp)
target_link_libraries(ajar_play PRIVATE ajar_trace_dds)

#   ajar_trace_synth   synthetic device emulators (door, drawer, slip, locked) written as traces
add_library(ajar_trace_synth_lib STATIC synth/device_synth.cpp)
target_include_directories(ajar_trace_synth_lib PUBLIC include)
target_link_libraries(ajar_trace_synth_lib PUBLIC ajar_mcap ajar_trace_qos ajar_trace_schemas ajar_msgs)
add_executable(ajar_trace_synth tools/make_traces.cpp)
target_link_libraries(ajar_trace_synth PRIVATE ajar_trace_synth_lib CLI11::CLI11)

#   ajar_trace_world   golden traces recorded from the emulated world (hw_emulators/traces/)
add_executable(ajar_trace_world tools/world_golden.cpp)
target_link_libraries(ajar_trace_world PRIVATE ajar_trace_dds ajar_msgs ajar_sim_observed_door CLI11::CLI11)
