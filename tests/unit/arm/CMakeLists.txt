# Unit tests of the arm core (no DDS): model -> KDL chain, EPC law, IK, hold logic, limits, and
# a closed loop against a KDL rigid-body model of the same arm.
ajar_add_gtest(arm_core_test
  SOURCES robot_chain_test.cpp epc_law_test.cpp ik_solver_test.cpp arm_controller_test.cpp
          command_limits_test.cpp arm_closed_loop_test.cpp
  LIBS ajar_arm_core
  LABELS unit arm)
