// ajar_arm --deployment FILE --component NAME: the arm + gripper + base driver (arm_node.hpp).
#include "arm_node.hpp"

int main(int argc, char** argv) { return ajar::runtime::run_node<ajar::arm::ArmNode>(argc, argv); }
