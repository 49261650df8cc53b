# Fuzz targets (issue 16, hostile input). Each target is one entry point,
# LLVMFuzzerTestOneInput in fuzz_<name>.cpp, with its valid inputs (ajar_fuzz_seeds()), built twice:
#   <name>_corpus  the normal compiler, no libFuzzer: runs the seeds, the committed corpus
#                  (tests/fuzz/corpus/<name>/: inputs that crashed once, kept as regressions) and
#                  N deterministic corruptions of the seeds. CTest <name>_corpus, label fuzz.
#   <name>         libFuzzer with AddressSanitizer and UndefinedBehaviorSanitizer (clang), when
#                  clang++ -fsanitize=fuzzer links on this machine (deployments/install-deps.sh
#                  installs Debian's clang and libclang-rt-14-dev). CTest <name>_live, label
#                  fuzz_live: fuzzes for AJAR_FUZZ_SECONDS (run_live.sh; a crash fails the test and
#                  says where the input is). By hand:
#                    build/tests/<name>_corpus --write-seeds /tmp/c && build/tests/<name> /tmp/c
#
# Targets: fuzz_trace_reader (MCAP reader), fuzz_idl_parser, fuzz_cdr_decoder (trace schemas and
# samples), fuzz_pbtxt (deployment, world, robot and component parameter loaders), fuzz_samples
# (planner, monitor, arm, F/T and tactile handling of every sample they read).
# Added once, from tests/CMakeLists.txt.
option(AJAR_FUZZ "build the libFuzzer targets when clang can (tests/fuzz)" ON)
set(AJAR_FUZZ_SECONDS 15 CACHE STRING "how long each <name>_live CTest fuzzes [s]")

# Does clang (the project's compiler, or clang++ beside it) link -fsanitize=fuzzer here?
set(AJAR_HAVE_LIBFUZZER OFF)
set(_fuzz_launcher "")
if(AJAR_FUZZ)
  set(_fuzz_check ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_check.cpp)
  file(WRITE ${_fuzz_check}
    "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(AJAR_CLANGXX ${CMAKE_CXX_COMPILER})
  else()
    find_program(AJAR_CLANGXX NAMES clang++ clang++-14)
  endif()
  if(AJAR_CLANGXX)
    execute_process(
      COMMAND ${AJAR_CLANGXX} -fsanitize=fuzzer,address,undefined ${_fuzz_check} -o ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_check
      RESULT_VARIABLE _fuzz_rc OUTPUT_QUIET ERROR_VARIABLE _fuzz_err)
    if(_fuzz_rc EQUAL 0)
      set(AJAR_HAVE_LIBFUZZER ON)
    else()
      message(STATUS "fuzz: ${AJAR_CLANGXX} -fsanitize=fuzzer does not link (apt-get install libclang-rt-14-dev): ${_fuzz_err}")
    endif()
  else()
    message(STATUS "fuzz: no clang++ (apt-get install clang libclang-rt-14-dev): libFuzzer targets skipped")
  endif()
  if(AJAR_HAVE_LIBFUZZER AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # GCC builds the project; the libFuzzer targets' compile and link commands run with clang++
    # (clang_launcher.sh), the rest of each target's command line as CMake made it.
    find_program(_fuzz_ccache ccache)
    if(NOT _fuzz_ccache)
      set(_fuzz_ccache none)
    endif()
    set(_fuzz_launcher ${CMAKE_CURRENT_SOURCE_DIR}/clang_launcher.sh ${_fuzz_ccache} ${AJAR_CLANGXX})
  endif()
  message(STATUS "fuzz: libFuzzer targets ${AJAR_HAVE_LIBFUZZER} (${AJAR_CLANGXX})")
endif()

# -O1 -g: readable sanitizer reports; -fno-sanitize-recover: undefined behaviour is a finding
# (libFuzzer keeps the input), not a line in the log.
# -UNDEBUG: a failed assert() is a finding too.
set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -O1 -g)

# The sources of library `lib`, as absolute paths (to compile them again with instrumentation).
function(_ajar_fuzz_sources_of lib out)
  get_target_property(_src ${lib} SOURCES)
  get_target_property(_dir ${lib} SOURCE_DIR)
  set(_abs)
  foreach(_s IN LISTS _src)
    if(IS_ABSOLUTE ${_s})
      list(APPEND _abs ${_s})
    else()
      list(APPEND _abs ${_dir}/${_s})
    endif()
  endforeach()
  set(${out} ${_abs} PARENT_SCOPE)
endfunction()

# ajar_add_fuzz_target(<name> SOURCES <entry and seeds> LIBS <libraries>
#                      [INSTRUMENT <sources under test, compiled into the libFuzzer binary>]
#                      [INSTRUMENT_LIBS <libraries whose sources are all under test>]
#                      [GENERATED <corruptions in the plain CTest>])
# The libFuzzer binary links LIBS too (for everything not under test); the sources under test
# define their symbols first, so the archives' uninstrumented copies are not pulled in.
function(ajar_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "GENERATED" "SOURCES;LIBS;INSTRUMENT;INSTRUMENT_LIBS" ${ARGN})
  if(NOT ARG_GENERATED)
    set(ARG_GENERATED 2000)
  endif()
  set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  add_executable(${name}_corpus ${ARG_SOURCES} fuzz_replay_main.cpp)
  target_link_libraries(${name}_corpus PRIVATE ${ARG_LIBS})
  target_include_directories(${name}_corpus PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR}/components)
  target_compile_definitions(${name}_corpus PRIVATE AJAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name}_corpus PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  set(_corpus_arg)
  if(EXISTS ${_corpus})
    set(_corpus_arg ${_corpus})
  endif()
  add_test(NAME ${name}_corpus COMMAND ${name}_corpus --generated ${ARG_GENERATED} ${_corpus_arg})
  set_tests_properties(${name}_corpus PROPERTIES LABELS "fuzz" TIMEOUT 300)

  if(NOT AJAR_HAVE_LIBFUZZER)
    return()
  endif()
  set(_instrumented ${ARG_INSTRUMENT})
  foreach(_lib IN LISTS ARG_INSTRUMENT_LIBS)
    _ajar_fuzz_sources_of(${_lib} _s)
    list(APPEND _instrumented ${_s})
  endforeach()
  add_executable(${name} ${ARG_SOURCES} ${_instrumented})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR}/components)
  foreach(_lib IN LISTS ARG_INSTRUMENT_LIBS)  # their private include folders (src/ next to the sources)
    get_target_property(_inc ${_lib} INCLUDE_DIRECTORIES)
    if(_inc)
      target_include_directories(${name} PRIVATE ${_inc})
    endif()
  endforeach()
  target_compile_definitions(${name} PRIVATE AJAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE ${_fuzz_flags} -UNDEBUG)
  target_link_options(${name} PRIVATE ${_fuzz_flags})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(_fuzz_launcher)
    list(GET _fuzz_launcher 0 _script)
    set(_link_launcher "${_script} none ${AJAR_CLANGXX}")  # ccache has nothing to cache in a link
    set_target_properties(${name} PROPERTIES CXX_COMPILER_LAUNCHER "${_fuzz_launcher}"
      RULE_LAUNCH_LINK "${_link_launcher}")
  endif()
  add_test(NAME ${name}_live
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_live.sh $<TARGET_FILE:${name}> $<TARGET_FILE:${name}_corpus>
            ${_corpus} ${CMAKE_BINARY_DIR}/tests/fuzz_live/${name} ${AJAR_FUZZ_SECONDS})
  set_tests_properties(${name}_live PROPERTIES LABELS "fuzz_live" TIMEOUT 300)
endfunction()

# The list of every IDL type for fuzz_types.cpp, from idl/CMakeLists.txt's <pkg>_IDL lists.
get_directory_property(_idl_vars DIRECTORY ${PROJECT_SOURCE_DIR}/idl VARIABLES)
list(FILTER _idl_vars INCLUDE REGEX "^[a-z0-9_]+_IDL$")
set(_types_list "")
set(_types_includes "")
foreach(_var IN LISTS _idl_vars)
  string(REGEX REPLACE "_IDL$" "" _pkg ${_var})
  get_directory_property(_types DIRECTORY ${PROJECT_SOURCE_DIR}/idl DEFINITION ${_var})
  foreach(_type IN LISTS _types)
    string(APPEND _types_list "AJAR_FUZZ_TYPE(${_pkg}, ${_type})\n")
    string(APPEND _types_includes "#include \"${_pkg}/${_type}PubSubTypes.h\"\n")
  endforeach()
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fuzz_types_list.inc CONTENT "${_types_list}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fuzz_types_includes.inc CONTENT "${_types_includes}")

if(TARGET ajar_mcap)
  ajar_add_fuzz_target(fuzz_trace_reader SOURCES fuzz_trace_reader.cpp
    LIBS ajar_mcap INSTRUMENT_LIBS ajar_mcap GENERATED 4000)
endif()
if(TARGET ajar_trace_idl AND TARGET ajar_trace_schemas)
  ajar_add_fuzz_target(fuzz_idl_parser SOURCES fuzz_idl_parser.cpp
    LIBS ajar_trace_idl ajar_trace_schemas INSTRUMENT_LIBS ajar_trace_idl GENERATED 3000)
  ajar_add_fuzz_target(fuzz_cdr_decoder SOURCES fuzz_cdr_decoder.cpp fuzz_types.cpp
    LIBS ajar_trace_idl ajar_trace_schemas ajar_msgs INSTRUMENT_LIBS ajar_trace_idl GENERATED 6000)
endif()
if(TARGET ajar_runtime AND TARGET ajar_sim_core AND TARGET ajar_arm_core AND TARGET ajar_planner_core
   AND TARGET ajar_monitor_core AND TARGET ajar_ft_sensor_core AND TARGET ajar_tactile_core
   AND TARGET ajar_perception_core AND TARGET ajar_camera_node)
  ajar_add_fuzz_target(fuzz_pbtxt SOURCES fuzz_pbtxt.cpp
    LIBS ajar_runtime ajar_sim_core ajar_arm_core ajar_planner_core ajar_monitor_core ajar_ft_sensor_core
         ajar_tactile_core ajar_perception_core ajar_camera_node
    INSTRUMENT ${PROJECT_SOURCE_DIR}/components/runtime/src/config.cpp
               ${PROJECT_SOURCE_DIR}/hw_emulators/sim/src/world_file.cpp
               ${PROJECT_SOURCE_DIR}/components/arm/src/arm_config.cpp
               ${PROJECT_SOURCE_DIR}/components/planner/src/settings.cpp
               ${PROJECT_SOURCE_DIR}/components/monitor/src/settings.cpp
               ${PROJECT_SOURCE_DIR}/components/ft_sensor/src/config.cpp
               ${PROJECT_SOURCE_DIR}/components/tactile/src/config.cpp
               ${PROJECT_SOURCE_DIR}/components/camera/node/camera_settings.cpp
    GENERATED 1500)
endif()
if(TARGET ajar_planner_node AND TARGET ajar_monitor_node AND TARGET ajar_arm_node AND TARGET ajar_sim_core
   AND TARGET ajar_ft_sensor_core AND TARGET ajar_tactile_core)
  ajar_add_fuzz_target(fuzz_samples SOURCES fuzz_samples.cpp fuzz_samples_seeds.cpp
    LIBS ajar_planner_node ajar_monitor_node ajar_arm_node ajar_sim_core ajar_ft_sensor_core ajar_tactile_core ajar_msgs
    INSTRUMENT ${PROJECT_SOURCE_DIR}/components/planner/node/convert.cpp
               ${PROJECT_SOURCE_DIR}/components/monitor/node/convert.cpp
               ${PROJECT_SOURCE_DIR}/components/arm/node/arm_messages.cpp
    INSTRUMENT_LIBS ajar_planner_core ajar_monitor_core ajar_arm_core ajar_ft_sensor_core ajar_tactile_core
    GENERATED 200)
endif()
if(TARGET ajar_bridge_protocol AND TARGET ajar_bridge_views)
  # What a Foxglove client sends `ajar bridge`, and the bus samples its views decode.
  ajar_add_fuzz_target(fuzz_bridge_protocol SOURCES fuzz_bridge_protocol.cpp
    LIBS ajar_bridge_protocol ajar_bridge_views ajar_msgs fastcdr
    INSTRUMENT_LIBS ajar_bridge_protocol ajar_bridge_views GENERATED 3000)
endif()
