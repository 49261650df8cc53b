// ajar_camera --deployment FILE --component NAME: the Kinect v1 driver (see camera_node.hpp).
#include "ajar/runtime/node.hpp"
#include "camera_node.hpp"

int main(int argc, char** argv) { return ajar::runtime::run_node<ajar::camera::CameraNode>(argc, argv); }
