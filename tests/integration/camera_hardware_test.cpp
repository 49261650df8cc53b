// The libfreenect backend is built and selected by configuration (source: SOURCE_HARDWARE); with
// no Kinect attached (as here) the component reports it clearly and exits non-zero, no crash.
#include <gtest/gtest.h>

#include "../support/domains.hpp"
#include "camera_process.hpp"

namespace {

using namespace std::chrono_literals;

TEST(CameraHardware, NoKinectAttachedIsAClearErrorAndNonZeroExit) {
  ajar::test::domain::Claim claim(ajar::test::domain::kCameraHardware);
  ASSERT_TRUE(claim.ok()) << claim.error();
  ajar::camera_test::BackgroundProcess camera(
      {ajar::camera_test::build_dir() + "/bin/ajar_camera", "--deployment",
       ajar::camera_test::source_dir() + "/tests/integration/data/camera_hardware.pbtxt", "--component", "camera"},
      ajar::camera_test::build_dir() + "/camera_hardware_test.log");
  ASSERT_TRUE(camera.started());
  // It ends by itself; terminate() only bounds the wait (SIGTERM on a finished process is a no-op).
  int code = -1;
  for (int i = 0; i < 300 && camera.running(); ++i) {
    std::mutex m;
    std::condition_variable cv;
    std::unique_lock<std::mutex> lock(m);
    cv.wait_for(lock, 100ms);  // bounded poll of the child's exit, 30 s at most
  }
  code = camera.terminate(5s);
  const std::string log = camera.log();
  EXPECT_NE(code, 0) << log;
  EXPECT_NE(code, -1) << "killed or hung, not a clean error exit\n" << log;
  EXPECT_TRUE(log.find("no Kinect found (freenect_num_devices = 0): connect one or use source: bus") !=
                  std::string::npos ||
              log.find("no Kinect found (freenect_init failed") != std::string::npos)
      << log;
}

}  // namespace
