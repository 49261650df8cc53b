// ajar_ft_sensor --deployment FILE --component NAME: the wrist F/T driver (ft_sensor_node.hpp).
#include "ajar/runtime/node.hpp"
#include "ft_sensor_node.hpp"

int main(int argc, char** argv) { return ajar::runtime::run_node<ajar::ft_sensor::FtSensorNode>(argc, argv); }
