# unit tests of planner
