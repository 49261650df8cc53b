// build/bin/ajar_perception --deployment FILE --component NAME (see perception_node.hpp).
#include "perception_node.hpp"

int main(int argc, char** argv) { return ajar::runtime::run_node<ajar::perception::PerceptionNode>(argc, argv); }
