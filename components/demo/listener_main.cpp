#include "listener_node.hpp"

int main(int argc, char** argv) { return ajar::runtime::run_node<ajar::demo::ListenerNode>(argc, argv); }
