// ajar_bridge --deployment FILE --component NAME: see bridge_node.hpp.
#include "ajar/runtime/node.hpp"
#include "bridge_node.hpp"

int main(int argc, char** argv) { return ajar::runtime::run_node<ajar::bridge::BridgeNode>(argc, argv); }
