# Schemas: OMG IDL for the wire (msg/), protobuf for the disk (config/).
#
# ajar_generate_idl(TARGET <lib> ROOT <dir> PACKAGES <pkg>...)
#   Runs fastddsgen -typeros2 -typeobject once per package directory <ROOT>/<pkg>/*.idl listed in
#   <pkg>_IDL, into ${CMAKE_CURRENT_BINARY_DIR}/gen/<pkg>/, and builds the results into <lib>.
#   Consumers include "<pkg>/<Type>.h" and "<pkg>/<Type>PubSubTypes.h".
#   fastddsgen also writes the files of every included IDL next to the ones asked for; only the
#   files of the package's own IDL are compiled, so each type is compiled exactly once.
find_program(FASTDDSGEN fastddsgen REQUIRED)

function(ajar_generate_idl)
  cmake_parse_arguments(ARG "" "TARGET;ROOT" "PACKAGES" ${ARGN})
  set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/gen)
  set(all_sources)
  set(all_idl)
  foreach(pkg IN LISTS ARG_PACKAGES)
    foreach(type IN LISTS ${pkg}_IDL)
      list(APPEND all_idl ${ARG_ROOT}/${pkg}/${type}.idl)
    endforeach()
  endforeach()
  foreach(pkg IN LISTS ARG_PACKAGES)
    set(idl_files)
    set(outputs)
    foreach(type IN LISTS ${pkg}_IDL)
      list(APPEND idl_files ${ARG_ROOT}/${pkg}/${type}.idl)
      foreach(suffix "" PubSubTypes TypeObject)
        list(APPEND outputs ${gen_root}/${pkg}/${type}${suffix}.cxx ${gen_root}/${pkg}/${type}${suffix}.h)
      endforeach()
    endforeach()
    # fastddsgen 2.3.0 crashes when a file it was given was already processed as an include of an
    # earlier one, so each package goes through one umbrella IDL that includes all its files.
    set(umbrella ${gen_root}/${pkg}_all.idl)
    set(umbrella_text "")
    foreach(type IN LISTS ${pkg}_IDL)
      string(APPEND umbrella_text "#include \"${pkg}/${type}.idl\"\n")
    endforeach()
    file(WRITE ${umbrella}.in "${umbrella_text}")
    configure_file(${umbrella}.in ${umbrella} COPYONLY)
    add_custom_command(
      OUTPUT ${outputs}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_root}/${pkg}
      COMMAND ${FASTDDSGEN} -typeros2 -typeobject -replace -I ${ARG_ROOT} -d ${gen_root}/${pkg} ${umbrella} > ${gen_root}/${pkg}.log
      DEPENDS ${all_idl} ${umbrella}
      COMMENT "fastddsgen: ${pkg}"
      VERBATIM)
    list(FILTER outputs INCLUDE REGEX "\\.cxx$")
    list(APPEND all_sources ${outputs})
  endforeach()
  add_library(${ARG_TARGET} STATIC ${all_sources})
  target_include_directories(${ARG_TARGET} PUBLIC ${gen_root})
  target_link_libraries(${ARG_TARGET} PUBLIC fastcdr fastrtps)
  # Generated code is not ours to warn about.
  target_compile_options(${ARG_TARGET} PRIVATE -w)
endfunction()

# ajar_generate_proto(TARGET <lib> PROTOS <file.proto>...)
#   protobuf_generate() into ${CMAKE_CURRENT_BINARY_DIR}/gen; consumers include "config/<name>.pb.h".
function(ajar_generate_proto)
  cmake_parse_arguments(ARG "" "TARGET" "PROTOS" ${ARGN})
  add_library(${ARG_TARGET} STATIC ${ARG_PROTOS})
  set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/gen)
  file(MAKE_DIRECTORY ${gen_root})
  protobuf_generate(TARGET ${ARG_TARGET} LANGUAGE cpp
    IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
    PROTOC_OUT_DIR ${gen_root})
  target_include_directories(${ARG_TARGET} PUBLIC ${gen_root})
  target_link_libraries(${ARG_TARGET} PUBLIC protobuf::libprotobuf)
  target_compile_options(${ARG_TARGET} PRIVATE -w)
endfunction()

# One list per package: the types it defines. Add a type here when you add its .idl.
set(builtin_interfaces_IDL Time)
set(rosgraph_msgs_IDL Clock)
set(std_msgs_IDL Header)
set(geometry_msgs_IDL Vector3 Point Quaternion Pose PoseStamped Wrench WrenchStamped Twist)
set(sensor_msgs_IDL JointState PointField PointCloud2 LaserScan Image)
set(device_IDL KinectFrame TactileRaw RawWrench ArmState ArmTorqueCommand GripperState
  GripperCommand BaseVelocity)
set(ajar_IDL CameraFrame TactileFrame TactileFeatures DoorObservation DoorMotion EquilibriumPoint
  GripperPose TaskGoal TaskStatus SemanticEvent Trigger SimTruth)

ajar_generate_idl(TARGET ajar_msgs ROOT ${CMAKE_CURRENT_SOURCE_DIR}/msg
  PACKAGES builtin_interfaces rosgraph_msgs std_msgs geometry_msgs sensor_msgs device ajar)

ajar_generate_proto(TARGET ajar_config PROTOS
  config/deployment.proto
  config/robot.proto
  config/world.proto
  config/knowledge_base.proto
  config/tactile.proto
  config/ft_sensor.proto
  config/camera.proto
  config/perception.proto
  config/arm.proto
  config/planner.proto
  config/monitor.proto
  config/sim.proto
  config/play.proto
  config/demo.proto)
