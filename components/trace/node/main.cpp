// ajar_play --deployment FILE --component NAME: see play_node.hpp.
#include "ajar/runtime/node.hpp"
#include "play_node.hpp"

int main(int argc, char** argv) { return ajar::runtime::run_node<ajar::trace::PlayNode>(argc, argv); }
