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
# What ajar's own code needs under -DAJAR_SANITIZE=ON (this target reaches exactly that code):
# - GCC's -Wmaybe-uninitialized gives false positives on the sanitizers' instrumentation (GCC's
#   manual says so): libstdc++'s own <regex> failed -Werror in domains_registry_test. Off there
#   only; the plain build keeps it.
# - Eigen allocates with its own "handmade" aligned malloc when __SANITIZE_ADDRESS__ is defined
#   (Eigen/src/Core/util/Memory.h), and with plain malloc otherwise, as Debian's KDL and PCL were
#   built: a KDL::JntArray that KDL's ChainIkSolverPos_LMA allocated and ajar's inlined Eigen code
#   resized was freed as a handmade block, a heap-buffer-overflow in every IK test (2026-12-24).
#   glibc's and ASan's malloc both return 16-byte-aligned blocks on x86-64, so the plain
#   allocator is right here too, and one allocator for all of ajar's code keeps its inline Eigen
#   functions the same in every object (generated code includes no Eigen).
if(AJAR_SANITIZE)
  target_compile_options(ajar_warnings INTERFACE -Wno-maybe-uninitialized)
  target_compile_definitions(ajar_warnings INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=1)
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
