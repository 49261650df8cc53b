# CTest case package_outside_project (label integration, tests/CMakeLists.txt): installs this
# build into a fresh prefix, configures and builds tests/package/ against it as another project
# would (find_package(ajar), nothing from the source or build tree but tests/support), runs its
# program, and runs an installed binary from a folder with no ajar files in it: `ajar world random`
# takes its default robot file from <prefix>/share/ajar, found from the binary's own path.
#   cmake -DAJAR_BUILD_DIR=build -DAJAR_SOURCE_DIR=. -DWORK_DIR=build/tests/package_work -P run_package_test.cmake
foreach(v AJAR_BUILD_DIR AJAR_SOURCE_DIR WORK_DIR)
  if(NOT ${v})
    message(FATAL_ERROR "run_package_test.cmake: pass -D${v}=...")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(outside ${WORK_DIR}/outside)
# The work folder keeps a fixed path, so ccache hits on the outside project from one run to the next.
file(REMOVE_RECURSE ${prefix} ${outside})
file(MAKE_DIRECTORY ${WORK_DIR}/elsewhere)

run("cmake --install" ${CMAKE_COMMAND} --install ${AJAR_BUILD_DIR} --prefix ${prefix})
foreach(f bin/ajar bin/ajar_planner lib/libajar_runtime.a lib/cmake/ajar/ajarConfig.cmake
          lib/cmake/ajar/ajarConfigVersion.cmake include/ajar/runtime/participant.hpp
          include/ajar/TaskGoal.h include/config/deployment.pb.h share/ajar/deployments/sim.pbtxt
          share/ajar/deployments/qos/ajar_qos.xml share/ajar/hw_emulators/worlds/default.pbtxt)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install lacks ${f} (cmake/AjarPackage.cmake installs it)")
  endif()
endforeach()

set(generator_args)
find_program(NINJA ninja)
if(NINJA)
  set(generator_args -G Ninja)
endif()
run("configuring tests/package against the install" ${CMAKE_COMMAND} -S ${AJAR_SOURCE_DIR}/tests/package
    -B ${outside} ${generator_args} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
    -DAJAR_TEST_SUPPORT_DIR=${AJAR_SOURCE_DIR}/tests/support)
run("building tests/package" ${CMAKE_COMMAND} --build ${outside})
execute_process(COMMAND ${outside}/ajar_package_check RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ajar_package_check failed (${rc})")
endif()

# An installed binary, run where there are no ajar files: its default robot comes from the prefix.
file(REMOVE ${WORK_DIR}/elsewhere/world.pbtxt)
execute_process(COMMAND ${prefix}/bin/ajar world random --seed 3 -o world.pbtxt
                WORKING_DIRECTORY ${WORK_DIR}/elsewhere RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed `ajar world random` outside the tree failed (${rc}):\n${out}\n${err}")
endif()
file(READ ${WORK_DIR}/elsewhere/world.pbtxt world)
if(NOT world MATCHES "robot: \"[^\"]*share/ajar/hw_emulators/worlds/robots/iiwa14_mobile.pbtxt\"")
  message(FATAL_ERROR "installed `ajar world random` did not take its robot from <prefix>/share/ajar:\n${world}")
endif()
message("ok    installed `ajar world random` took its robot from <prefix>/share/ajar")
