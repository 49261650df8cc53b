# ajar as a package (issue 11): `cmake --install build --prefix P` installs
#   P/bin/                     every component binary and the `ajar` command
#   P/lib/libajar_*.a          the runtime, the generated message and config libraries, the cores
#   P/include/                 their headers (ajar/<part>/..., generated <pkg>/<Type>.h, config/*.pb.h)
#   P/lib/cmake/ajar/          ajarConfig.cmake, its version file and the ajar:: targets
#   P/share/ajar/              deployments/ (QoS profiles, robots) and hw_emulators/{worlds,traces}/,
#                              in the layout of the source tree, so the relative paths inside the
#                              files hold; binaries find it from their own path (data_files.hpp)
# Another project then writes
#   find_package(ajar 0.1 REQUIRED)            # or COMPONENTS perception sim (PCL, OpenCV, MuJoCo)
#   target_link_libraries(app PRIVATE ajar::runtime ajar::planner_core)
# tests/package/ is such a project, built and run against an install by CTest.
#
# Included at the end of the top-level CMakeLists.txt, after every part: the parts' own
# CMakeLists.txt stay free of install rules. Include folders under the source or build tree are
# rewritten here to BUILD_INTERFACE, with include/ as their INSTALL_INTERFACE.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(AJAR_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ajar)

# Install target `lib` in export set `set` as ajar::<lib without "ajar_">, with its headers.
function(ajar_install_library lib set)
  if(NOT TARGET ${lib})
    return()
  endif()
  string(REGEX REPLACE "^ajar_" "" export_name ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${export_name})
  get_target_property(dirs ${lib} INTERFACE_INCLUDE_DIRECTORIES)
  set(rewritten)
  if(dirs)
    foreach(d IN LISTS dirs)
      if(d MATCHES "^\\$<")  # already a generator expression
        list(APPEND rewritten "${d}")
      elseif(d MATCHES "^${PROJECT_SOURCE_DIR}/" OR d MATCHES "^${PROJECT_BINARY_DIR}/")
        list(APPEND rewritten "$<BUILD_INTERFACE:${d}>")
        # Generated headers are installed once, below; hand-written ones from their folder.
        if(NOT d MATCHES "^${PROJECT_BINARY_DIR}/")
          install(DIRECTORY ${d}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
                  FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
        endif()
      else()  # a system folder (KDL's): kept as it is
        list(APPEND rewritten "${d}")
      endif()
    endforeach()
  endif()
  list(APPEND rewritten "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  list(REMOVE_DUPLICATES rewritten)
  set_target_properties(${lib} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${rewritten}")
  install(TARGETS ${lib} EXPORT ${set}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# Every executable defined in `dir` and its subfolders, but tests/ (tests and benchmarks).
function(ajar_collect_executables dir out)
  set(found)
  if(dir MATCHES "^${PROJECT_SOURCE_DIR}/tests(/|$)")
    set(${out} "" PARENT_SCOPE)
    return()
  endif()
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE")
      list(APPEND found ${t})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(s IN LISTS subdirs)
    ajar_collect_executables(${s} sub)
    list(APPEND found ${sub})
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

# The core set: what needs Fast DDS, protobuf, Eigen, spdlog, CLI11, KDL, zstd/lz4/zlib only.
set(AJAR_EXPORTED_CORE ajar_msgs ajar_config ajar_data_files ajar_runtime ajar_task_vocabulary
  ajar_planner_core ajar_monitor_core ajar_tactile_core ajar_netft_rdt ajar_ft_sensor_core
  ajar_camera_core ajar_arm_core ajar_mcap ajar_trace_idl)
foreach(lib IN LISTS AJAR_EXPORTED_CORE)
  ajar_install_library(${lib} ajarTargets)
endforeach()
# Components of the package, each with its heavier dependencies (find_package(ajar COMPONENTS ...)).
set(AJAR_EXPORTED_PERCEPTION ajar_perception_pcl ajar_perception_core)
set(AJAR_EXPORTED_SIM ajar_sim_core)
foreach(lib IN LISTS AJAR_EXPORTED_PERCEPTION)
  ajar_install_library(${lib} ajarPerceptionTargets)
endforeach()
foreach(lib IN LISTS AJAR_EXPORTED_SIM)
  ajar_install_library(${lib} ajarSimTargets)
endforeach()

# Generated headers: fastddsgen's <pkg>/<Type>*.h and protoc's config/*.pb.h.
install(DIRECTORY ${PROJECT_BINARY_DIR}/idl/gen/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h" PATTERN "tmp" EXCLUDE)

install(EXPORT ajarTargets NAMESPACE ajar:: DESTINATION ${AJAR_INSTALL_CMAKEDIR})
if(TARGET ajar_perception_core)
  install(EXPORT ajarPerceptionTargets NAMESPACE ajar:: DESTINATION ${AJAR_INSTALL_CMAKEDIR})
endif()
if(TARGET ajar_sim_core)
  install(EXPORT ajarSimTargets NAMESPACE ajar:: DESTINATION ${AJAR_INSTALL_CMAKEDIR})
endif()

# Binaries: the components find each other in their own folder (the launcher's self_dir()).
ajar_collect_executables(${PROJECT_SOURCE_DIR} ajar_executables)
install(TARGETS ${ajar_executables} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Shipped files, in the source layout (see data_files.hpp).
set(AJAR_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/ajar)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deployments/ DESTINATION ${AJAR_INSTALL_DATADIR}/deployments
        FILES_MATCHING PATTERN "*.pbtxt" PATTERN "*.xml" PATTERN "*.pem" PATTERN "*.p7s"
        # DDS-Security keys made in the tree (make_keys.sh ... deployments/secure/keys) hold private
        # keys: never shipped; the script and its topic table are, to make keys where installed.
        REGEX "/secure/keys(/|$)" EXCLUDE)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deployments/secure/make_keys.sh DESTINATION ${AJAR_INSTALL_DATADIR}/deployments/secure)
install(FILES ${PROJECT_SOURCE_DIR}/deployments/secure/topics.txt DESTINATION ${AJAR_INSTALL_DATADIR}/deployments/secure)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/hw_emulators/worlds/ DESTINATION ${AJAR_INSTALL_DATADIR}/hw_emulators/worlds
        FILES_MATCHING PATTERN "*.pbtxt" PATTERN "*.xml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/hw_emulators/traces/ DESTINATION ${AJAR_INSTALL_DATADIR}/hw_emulators/traces
        FILES_MATCHING PATTERN "*.mcap" PATTERN "README.md")

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/ajarConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ajarConfig.cmake INSTALL_DESTINATION ${AJAR_INSTALL_CMAKEDIR}
  PATH_VARS AJAR_INSTALL_DATADIR)
# 0.x: a minor version may break the interface, so only the same minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ajarConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ajarConfig.cmake ${PROJECT_BINARY_DIR}/ajarConfigVersion.cmake
        DESTINATION ${AJAR_INSTALL_CMAKEDIR})
