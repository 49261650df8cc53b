# Each component: a core library without DDS (unit-tested with fixed inputs), a thin node that binds
# it to topics, and a main of a few lines producing build/bin/ajar_<kind>.
add_subdirectory(runtime)
# The planner-monitor vocabulary (no DDS): built with the runtime, whichever parts are chosen.
add_subdirectory(task)
ajar_add_part(demo)
ajar_add_part(tactile)
ajar_add_part(ft_sensor)
ajar_add_part(camera)
ajar_add_part(perception)
ajar_add_part(arm)
ajar_add_part(planner)
ajar_add_part(monitor)
