// ajar_planner --deployment FILE --component NAME: the door-opening planner (planner_node.hpp).
#include "planner_node.hpp"

int main(int argc, char** argv) { return ajar::runtime::run_node<ajar::planner::PlannerNode>(argc, argv); }
