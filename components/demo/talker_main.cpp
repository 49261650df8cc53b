#include "talker_node.hpp"

int main(int argc, char** argv) { return ajar::runtime::run_node<ajar::demo::TalkerNode>(argc, argv); }
