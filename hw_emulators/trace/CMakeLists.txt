# hw_emulators/trace
