# Each component: a core library without DDS (unit-tested with fixed inputs), a thin node that binds
# it to topics, and a main of a few lines producing build/bin/ajar_<kind>.
add_subdirectory(runtime)
add_subdirectory(demo)
add_subdirectory(tactile)
add_subdirectory(ft_sensor)
add_subdirectory(camera)
add_subdirectory(perception)
add_subdirectory(arm)
add_subdirectory(planner)
add_subdirectory(monitor)
add_subdirectory(cli)
