# unit tests of tactile
