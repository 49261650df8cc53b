// Kinect v1 through libfreenect (Debian's libfreenect-dev). Depth in FREENECT_DEPTH_REGISTERED
// mode: millimetres (0 = no value), aligned to the 640 x 480 RGB image, so the frame it emits is
// a DEPTH_MILLIMETRES KinectFrame with registered rgb, like the bus carries. Registered depth is in
// the RGB camera's geometry: set fx, fy, cx, cy of the deployment to that camera's calibration.
#include <libfreenect.h>

#include <atomic>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <sys/time.h>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>

#include "kinect_source.hpp"

namespace ajar::camera {

namespace {

class FreenectSource final : public KinectSource {
 public:
  FreenectSource(runtime::NodeContext& ctx, FrameCallback cb)
      : ctx_(ctx), callback_(std::move(cb)), frame_(std::make_unique<device::msg::KinectFrame>()) {
    if (freenect_init(&context_, nullptr) < 0 || context_ == nullptr) {
      throw std::runtime_error(
          "no Kinect found (freenect_init failed: libusb cannot start, is /dev/bus/usb available?): "
          "connect one or use source: bus");
    }
    freenect_set_log_level(context_, FREENECT_LOG_WARNING);
    freenect_select_subdevices(context_, FREENECT_DEVICE_CAMERA);
    const int devices = freenect_num_devices(context_);
    if (devices <= 0) {
      shutdown();
      throw std::runtime_error("no Kinect found (freenect_num_devices = " + std::to_string(devices) +
                               "): connect one or use source: bus");
    }
    if (freenect_open_device(context_, &device_, 0) < 0) {
      shutdown();
      throw std::runtime_error("Kinect 0 of " + std::to_string(devices) +
                               " cannot be opened (in use by another program, or no USB permission: "
                               "add a udev rule for 045e:02ae)");
    }
    freenect_set_user(device_, this);
    if (freenect_set_depth_mode(device_, freenect_find_depth_mode(FREENECT_RESOLUTION_MEDIUM,
                                                                  FREENECT_DEPTH_REGISTERED)) < 0 ||
        freenect_set_video_mode(device_, freenect_find_video_mode(FREENECT_RESOLUTION_MEDIUM,
                                                                  FREENECT_VIDEO_RGB)) < 0) {
      shutdown();
      throw std::runtime_error("Kinect: 640 x 480 registered depth + RGB modes not supported by this device");
    }
    rgb_.assign(sizeof(frame_->rgb()), 0);
    freenect_set_depth_callback(device_, &FreenectSource::on_depth);
    freenect_set_video_callback(device_, &FreenectSource::on_video);
    frame_->depth_encoding(device::msg::KinectFrame_Constants::DEPTH_MILLIMETRES);
    ctx_.log().info("Kinect opened ({} found), registered depth in mm + RGB at 640 x 480", devices);
  }

  ~FreenectSource() override {
    stop();
    shutdown();
  }

  void start() override {
    if (running_.exchange(true)) return;
    freenect_start_video(device_);
    freenect_start_depth(device_);
    events_ = std::thread([this] {
      while (running_.load()) {
        timeval timeout{0, 100000};  // wake every 100 ms to see stop()
        if (freenect_process_events_timeout(context_, &timeout) < 0) {
          ctx_.log().error("Kinect: USB event processing failed (device unplugged?)");
          ctx_.request_exit(1);
          break;
        }
      }
    });
  }

  void stop() override {
    if (!running_.exchange(false)) return;
    if (events_.joinable()) events_.join();
    freenect_stop_depth(device_);
    freenect_stop_video(device_);
  }

 private:
  static void on_video(freenect_device* dev, void* rgb, uint32_t) {
    auto* self = static_cast<FreenectSource*>(freenect_get_user(dev));
    std::lock_guard<std::mutex> lock(self->rgb_mutex_);
    std::memcpy(self->rgb_.data(), rgb, self->rgb_.size());
  }
  // Each depth frame goes out with the latest RGB image (both at 30 Hz, within one frame).
  static void on_depth(freenect_device* dev, void* depth, uint32_t) {
    auto* self = static_cast<FreenectSource*>(freenect_get_user(dev));
    device::msg::KinectFrame& f = *self->frame_;
    f.stamp(runtime::to_msg(self->ctx_.clock().now()));
    f.sequence_number(self->sequence_++);
    std::memcpy(f.depth().data(), depth, sizeof(f.depth()));
    {
      std::lock_guard<std::mutex> lock(self->rgb_mutex_);
      std::memcpy(f.rgb().data(), self->rgb_.data(), self->rgb_.size());
    }
    self->callback_(f);
  }

  void shutdown() {
    if (device_ != nullptr) freenect_close_device(device_);
    device_ = nullptr;
    if (context_ != nullptr) freenect_shutdown(context_);
    context_ = nullptr;
  }

  runtime::NodeContext& ctx_;
  FrameCallback callback_;
  freenect_context* context_ = nullptr;
  freenect_device* device_ = nullptr;
  std::unique_ptr<device::msg::KinectFrame> frame_;  // 2.5 MB: on the heap, reused
  std::vector<std::uint8_t> rgb_;
  std::mutex rgb_mutex_;
  std::uint32_t sequence_ = 0;
  std::atomic<bool> running_{false};
  std::thread events_;
};

}  // namespace

std::unique_ptr<KinectSource> make_freenect_source(runtime::NodeContext& ctx, KinectSource::FrameCallback cb) {
  return std::make_unique<FreenectSource>(ctx, std::move(cb));
}

}  // namespace ajar::camera
