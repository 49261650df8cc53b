# ajar_warnings: the warning flags of ajar's own code (components/, hw_emulators/, tests/), not of
# the code fastddsgen and protoc generate (idl/: compiled with -w). AJAR_WERROR=ON makes them
# errors; tests/run.sh (what CI runs) turns it on, so a warning fails CI instead of piling up.
# The libFuzzer builds compiled by clang (tests/fuzz) get the flags but never -Werror: another
# compiler's warnings, on code GCC has already checked.
#   -Wno-unused-parameter: interfaces (listeners, devices) take arguments an implementation ignores.
set(AJAR_WARNING_FLAGS -Wall -Wextra -Wno-unused-parameter)
add_library(ajar_warnings INTERFACE)
target_compile_options(ajar_warnings INTERFACE ${AJAR_WARNING_FLAGS})
option(AJAR_WERROR "warnings are errors in ajar's own code (tests/run.sh and CI)" OFF)
if(AJAR_WERROR)
  target_compile_options(ajar_warnings INTERFACE -Werror)
endif()

# Links ajar_warnings into every compiled target defined in `dir` and its subfolders (idl/ skipped). Called once
# at the end of the top-level CMakeLists.txt, so the parts' CMakeLists.txt need not name it.
# $<BUILD_INTERFACE:...>: the flags are the build's, never part of an installed target.
function(ajar_apply_warnings dir)
  if(dir MATCHES "^${PROJECT_SOURCE_DIR}/idl(/|$)")
    return()
  endif()
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(NOT type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
      continue()
    endif()
    get_target_property(launcher ${t} CXX_COMPILER_LAUNCHER)
    if(launcher MATCHES "clang_launcher")
      # A libFuzzer build (tests/fuzz/clang_launcher.sh): clang's warnings shown, never errors.
      target_compile_options(${t} BEFORE PRIVATE ${AJAR_WARNING_FLAGS})
      continue()
    endif()
    target_link_libraries(${t} PRIVATE $<BUILD_INTERFACE:ajar_warnings>)
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(s IN LISTS subdirs)
    ajar_apply_warnings(${s})
  endforeach()
endfunction()
