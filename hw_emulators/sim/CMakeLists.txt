# hw_emulators/sim: the MuJoCo world that plays the device end of every hw/* topic.
#   ajar_sim_core  world files, MJCF builder, physics, sensor emulation, Kinect rendering (no DDS)
#   ajar_sim_cli   `ajar world random --seed S -o FILE` (linked into the `ajar` CLI by the lead)
#   ajar_sim       the component binary (kind `sim`), thin DDS node over the core
# MuJoCo and EGL headers stay inside src/: the public headers only forward-declare mjModel.
find_package(mujoco REQUIRED)
find_library(AJAR_EGL_LIBRARY EGL)
find_library(AJAR_OPENGL_LIBRARY OpenGL)

add_library(ajar_sim_core STATIC
  src/world_file.cpp
  src/random_world.cpp
  src/world_truth.cpp
  src/mjcf_builder.cpp
  src/mjcf_fixture.cpp
  src/mjcf_external.cpp
  src/world.cpp
  src/world_sensors.cpp
  src/tactile_model.cpp
  src/kinect_model.cpp
  src/kinect_renderer.cpp)
target_include_directories(ajar_sim_core PUBLIC include)
target_link_libraries(ajar_sim_core PUBLIC ajar_config PRIVATE mujoco::mujoco Eigen3::Eigen Threads::Threads)
if(AJAR_EGL_LIBRARY AND AJAR_OPENGL_LIBRARY)
  target_link_libraries(ajar_sim_core PRIVATE ${AJAR_EGL_LIBRARY} ${AJAR_OPENGL_LIBRARY})
  target_compile_definitions(ajar_sim_core PRIVATE AJAR_SIM_HAVE_EGL=1)
endif()

add_library(ajar_sim_cli STATIC src/cli.cpp)
target_include_directories(ajar_sim_cli PUBLIC include)
target_link_libraries(ajar_sim_cli PUBLIC CLI11::CLI11 PRIVATE ajar_sim_core ajar_data_files)

if(TARGET ajar_runtime)
  # The lockstep judge (no DDS: the runtime's progress structs only).
  add_library(ajar_sim_lockstep STATIC src/lockstep_barrier.cpp)
  target_include_directories(ajar_sim_lockstep PUBLIC include ${PROJECT_SOURCE_DIR}/components/runtime/include)
  # The door/observation of a perfect perception, for tests and the golden-trace recorder.
  add_library(ajar_sim_observed_door STATIC src/observed_door.cpp)
  target_include_directories(ajar_sim_observed_door PUBLIC include)
  target_link_libraries(ajar_sim_observed_door PUBLIC ajar_msgs)
  add_library(ajar_sim_node STATIC node/sim_node.cpp node/kinect_publisher.cpp)
  target_include_directories(ajar_sim_node PUBLIC node)
  target_link_libraries(ajar_sim_node PUBLIC ajar_runtime ajar_msgs ajar_sim_core ajar_sim_lockstep)
  add_executable(ajar_sim node/main.cpp)
  target_link_libraries(ajar_sim PRIVATE ajar_sim_node)
endif()
