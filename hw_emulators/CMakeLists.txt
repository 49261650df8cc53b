# Emulated hardware: MCAP traces (record/replay) and the MuJoCo world. They play the device end of
# the hw/* topics; components never link them.
add_subdirectory(trace)
add_subdirectory(sim)
