// ajar_sim: the emulated world component (kind `sim`), see sim_node.hpp.
//   ajar_sim --deployment FILE --component NAME
#include "ajar/runtime/node.hpp"
#include "sim_node.hpp"

int main(int argc, char** argv) { return ajar::runtime::run_node<ajar::sim::SimNode>(argc, argv); }
