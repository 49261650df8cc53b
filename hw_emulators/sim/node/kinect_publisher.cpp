#include "kinect_publisher.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cstring>

#include <spdlog/spdlog.h>

#include "ajar/sim/kinect_model.hpp"
#include "ajar/sim/kinect_renderer.hpp"

namespace ajar::sim {
namespace {

// A world started real-time (`chrt -f`, for a wall-time deployment's 1 kHz loops): the render
// thread, and Mesa's llvmpipe threads it starts (they inherit its policy), run SCHED_OTHER. At the
// stepping thread's own FIFO priority they kept both cores for milliseconds per frame, and a
// SCHED_FIFO thread is never preempted by its equals: the world's 1 ms steps came up to 5 ms late
// (bench_control_loop --rt 20: the arm's period jitter p99 1.6 ms, 0.11 ms with the Kinect off).
void render_outside_real_time() {
  int policy = SCHED_OTHER;
  sched_param param{};
  if (pthread_getschedparam(pthread_self(), &policy, &param) != 0) return;
  if (policy != SCHED_FIFO && policy != SCHED_RR) return;
  param.sched_priority = 0;
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &param);
}

}  // namespace

KinectPublisher::KinectPublisher(ajar::runtime::NodeContext& ctx, const World& world, bool lockstep, uint64_t seed)
    : ctx_(ctx), lockstep_(lockstep), seed_(seed), noise_(!world.config().noise().kinect_noise_off()) {
  writer_ = ctx.make_writer<device::msg::KinectFramePubSubType>("hw/kinect/frame", "camera_frame");
  thread_ = std::thread([this, &world] { render_loop(world); });
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [this] { return ready_; });
}

KinectPublisher::~KinectPublisher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void KinectPublisher::expose(std::vector<double> qpos, ajar::runtime::Time stamp) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (backend_.empty()) return;  // renderer failed to start: logged once
    todo_ = Job{std::move(qpos), stamp, sequence_++};
  }
  cv_.notify_all();
}

void KinectPublisher::publish_pending() {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [this] { return stop_ || done_ || (!todo_ && !rendering_); });
  if (!done_) return;
  publish(*rendering_);
  rendering_.reset();
  done_ = false;
  lock.unlock();
  cv_.notify_all();
}

void KinectPublisher::publish(const Job& job) {
  device::msg::KinectFrame* frame = writer_->loan();
  const bool loaned = frame != nullptr;
  if (!loaned) {
    if (!fallback_) fallback_ = std::make_unique<device::msg::KinectFrame>();
    frame = fallback_.get();
  }
  frame->stamp(ajar::runtime::to_msg(job.stamp));
  frame->sequence_number(job.sequence);
  frame->depth_encoding(device::msg::KinectFrame_Constants::DEPTH_MILLIMETRES);
  std::copy_n(depth_mm_.data(), std::min(depth_mm_.size(), frame->depth().size()), frame->depth().data());
  std::copy_n(rgb_.data(), std::min(rgb_.size(), frame->rgb().size()), frame->rgb().data());
  if (loaned) writer_->publish_loan(frame);
  else writer_->publish(*frame);
}

void KinectPublisher::render_loop(const World& world) {
  render_outside_real_time();  // before the renderer starts Mesa's threads
  std::unique_ptr<KinectRenderer> renderer;
  try {
    const int ds = static_cast<int>(std::max<uint32_t>(1, world.config().kinect().downsample()));
    renderer = std::make_unique<KinectRenderer>(world, world.config().kinect().renderer(), 2, ds);
    ctx_.log().info("Kinect: {} ({}), {} Hz, rendered at {} x {}", renderer->backend_name(), renderer->note(),
                    world.config().kinect().rate_hz(), renderer->width(), renderer->height());
  } catch (const std::exception& e) {
    ctx_.log().error("Kinect renderer unavailable, no hw/kinect/frame: {}", e.what());
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    backend_ = renderer ? renderer->backend_name() : "";
    ready_ = true;
  }
  cv_.notify_all();
  if (!renderer) return;
  std::vector<float> depth_m;
  std::vector<uint16_t> coarse_mm;   // downsampled render: modelled at its own size, then spread
  std::vector<uint8_t> coarse_rgb;
  const int factor = KinectIntrinsics::kWidth / renderer->width();
  const KinectNoiseModel model = [&] {
    KinectNoiseModel m;
    m.noise = noise_;
    return m;
  }();
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    // Lockstep renders the next job only once the previous one was published.
    cv_.wait(lock, [this] { return stop_ || (todo_ && !(lockstep_ && rendering_)); });
    if (stop_) return;
    rendering_ = std::move(todo_);
    todo_.reset();
    Job& job = *rendering_;
    lock.unlock();
    const uint64_t key = seed_ * 0x9E3779B97F4A7C15ull + job.sequence;
    if (factor == 1) {
      renderer->render(job.qpos, depth_m, rgb_);
      model.apply(depth_m, depth_mm_, key);
    } else {
      renderer->render(job.qpos, depth_m, coarse_rgb);
      model.apply(depth_m, coarse_mm, key, renderer->width(), renderer->height());
      upsample(coarse_mm, renderer->width(), renderer->height(), 1, factor, depth_mm_);
      upsample(coarse_rgb, renderer->width(), renderer->height(), 3, factor, rgb_);
    }
    if (!lockstep_) publish(job);
    lock.lock();
    if (lockstep_) {
      done_ = true;
    } else {
      rendering_.reset();
    }
    cv_.notify_all();
  }
}

}  // namespace ajar::sim
