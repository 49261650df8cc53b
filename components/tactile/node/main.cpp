// ajar_tactile --deployment FILE --component NAME: the tactile matrix driver (tactile_node.hpp).
#include "ajar/runtime/node.hpp"
#include "tactile_node.hpp"

int main(int argc, char** argv) { return ajar::runtime::run_node<ajar::tactile::TactileNode>(argc, argv); }
