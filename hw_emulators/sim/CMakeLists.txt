# hw_emulators/sim
