# runtime unit tests
