# Each component: a core library without DDS (unit-tested with fixed inputs), a thin node that binds
# it to topics, and a main of a few lines producing build/bin/ajar_<kind>.
add_subdirectory(runtime)
# The planner-monitor vocabulary (no DDS): built with the runtime, whichever parts are chosen.
add_subdirectory(task)
# MCAP traces of the bus: record, play (the replay emulator ajar_play), synthesise, inspect.
# Before hw_emulators/: netft (fed by hw/ft/raw or a trace) needs ajar_mcap.
ajar_add_part(trace)
ajar_add_part(demo)
ajar_add_part(tactile)
ajar_add_part(ft_sensor)
ajar_add_part(camera)
ajar_add_part(perception)
ajar_add_part(arm)
ajar_add_part(planner)
ajar_add_part(monitor)
# The bus over the Foxglove WebSocket protocol (`ajar bridge`): trace's raw readers and schemas.
if(TARGET ajar_trace_dds)
  ajar_add_part(bridge)
endif()
