# Emulated hardware: the MuJoCo world and device emulators (netft: an ATI Net F/T box on UDP).
# They play the device end of the hw/* topics; component nodes never link them (tools do: eval,
# components/trace's ajar_trace_world). Recording and replaying MCAP traces is components/trace
# (its replay emulator ajar_play included); the shipped traces are data, in hw_emulators/traces/.
ajar_add_part(sim)
ajar_add_part(netft)
