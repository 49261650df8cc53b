# unit tests of camera
