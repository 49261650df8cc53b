// ajar_monitor --deployment FILE --component NAME: the semantic monitor (monitor_node.hpp).
#include "monitor_node.hpp"

int main(int argc, char** argv) { return ajar::runtime::run_node<ajar::monitor::MonitorNode>(argc, argv); }
