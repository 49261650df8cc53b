# Emulated hardware: MCAP traces (record/replay) and the MuJoCo world. They play the device end of
# the hw/* topics; components never link them.
ajar_add_part(trace)
ajar_add_part(sim)
