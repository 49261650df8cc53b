# unit tests of arm
