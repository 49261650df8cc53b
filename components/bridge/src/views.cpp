#include "ajar/bridge/views.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include "ajar/CameraFrame.h"
#include "ajar/DoorObservation.h"

namespace ajar::bridge::views {

namespace {

// The Foxglove types these views use, as OMG IDL (field names and order as Foxglove's schema
// reference documents them; the newest optional fields are left out, panels do not need them).
const char* kCommonIdl = R"(module foxglove {
  struct Time { uint32 sec; uint32 nsec; };
  struct Duration { int32 sec; uint32 nsec; };
  struct Vector3 { double x; double y; double z; };
  struct Quaternion { double x; double y; double z; double w; };
  struct Pose { Vector3 position; Quaternion orientation; };
  struct Point3 { double x; double y; double z; };
  struct Color { double r; double g; double b; double a; };
};
)";

const char* kRawImageIdl = R"(module foxglove {
  struct RawImage {
    Time timestamp;
    string frame_id;
    uint32 width;
    uint32 height;
    string encoding;
    uint32 step;
    sequence<uint8> data;
  };
};
)";

const char* kPointCloudIdl = R"(module foxglove {
  enum NumericType { UNKNOWN, UINT8, INT8, UINT16, INT16, UINT32, INT32, FLOAT32, FLOAT64 };
  struct PackedElementField { string name; uint32 offset; NumericType type; };
  struct PointCloud {
    Time timestamp;
    string frame_id;
    Pose pose;
    uint32 point_stride;
    sequence<PackedElementField> fields;
    sequence<uint8> data;
  };
};
)";

const char* kSceneUpdateIdl = R"(module foxglove {
  struct KeyValuePair { string key; string value; };
  struct ArrowPrimitive { Pose pose; double shaft_length; double shaft_diameter; double head_length; double head_diameter; Color color; };
  struct CubePrimitive { Pose pose; Vector3 size; Color color; };
  struct SpherePrimitive { Pose pose; Vector3 size; Color color; };
  struct CylinderPrimitive { Pose pose; Vector3 size; double bottom_scale; double top_scale; Color color; };
  enum LineType { LINE_STRIP, LINE_LOOP, LINE_LIST };
  struct LinePrimitive { LineType type; Pose pose; double thickness; boolean scale_invariant; sequence<Point3> points; Color color; sequence<Color> colors; sequence<uint32> indices; };
  struct TriangleListPrimitive { Pose pose; sequence<Point3> points; Color color; sequence<Color> colors; sequence<uint32> indices; };
  struct TextPrimitive { Pose pose; boolean billboard; double font_size; boolean scale_invariant; Color color; string text; };
  struct ModelPrimitive { Pose pose; Vector3 scale; Color color; boolean override_color; string url; string media_type; sequence<uint8> data; };
  struct SceneEntity {
    Time timestamp;
    string frame_id;
    string id;
    Duration lifetime;
    boolean frame_locked;
    sequence<KeyValuePair> metadata;
    sequence<ArrowPrimitive> arrows;
    sequence<CubePrimitive> cubes;
    sequence<SpherePrimitive> spheres;
    sequence<CylinderPrimitive> cylinders;
    sequence<LinePrimitive> lines;
    sequence<TriangleListPrimitive> triangles;
    sequence<TextPrimitive> texts;
    sequence<ModelPrimitive> models;
  };
  enum SceneEntityDeletionType { MATCHING_ID, ALL };
  struct SceneEntityDeletion { Time timestamp; SceneEntityDeletionType type; string id; };
  struct SceneUpdate { sequence<SceneEntityDeletion> deletions; sequence<SceneEntity> entities; };
};
)";

// Classic CDR, little endian, as Fast CDR and @foxglove/cdr write it: each primitive aligned to
// its size, counted from the end of the 4-byte encapsulation header.
class CdrOut {
 public:
  CdrOut() { bytes_.assign({0x00, 0x01, 0x00, 0x00}); }  // CDR_LE, no options
  void u8(uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void u32(uint32_t v) { put(&v, 4); }
  void i32(int32_t v) { put(&v, 4); }
  void f32(float v) { put(&v, 4); }
  void f64(double v) { put(&v, 8); }
  void str(const std::string& s) {
    u32(static_cast<uint32_t>(s.size() + 1));
    bytes_.append(s);
    bytes_.push_back('\0');
  }
  void octets(const uint8_t* data, size_t n) {
    u32(static_cast<uint32_t>(n));
    bytes_.append(reinterpret_cast<const char*>(data), n);
  }
  std::string take() { return std::move(bytes_); }

 private:
  void put(const void* v, size_t n) {  // the host is little endian (x86-64, aarch64)
    while ((bytes_.size() - 4) % n != 0) bytes_.push_back('\0');
    bytes_.append(static_cast<const char*>(v), n);
  }
  std::string bytes_;
};

struct Vec {
  double x, y, z;
};
struct Quat {
  double x, y, z, w;
};
struct Rgba {
  double r, g, b, a;
};

void time(CdrOut& o, int32_t sec, uint32_t nsec) {
  o.u32(sec < 0 ? 0u : static_cast<uint32_t>(sec));
  o.u32(nsec);
}
void vec(CdrOut& o, const Vec& v) {
  o.f64(v.x);
  o.f64(v.y);
  o.f64(v.z);
}
void pose(CdrOut& o, const Vec& p, const Quat& q) {
  vec(o, p);
  o.f64(q.x);
  o.f64(q.y);
  o.f64(q.z);
  o.f64(q.w);
}
void color(CdrOut& o, const Rgba& c) {
  o.f64(c.r);
  o.f64(c.g);
  o.f64(c.b);
  o.f64(c.a);
}

double dot(const Vec& a, const Vec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec cross(const Vec& a, const Vec& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

// The rotation taking the x axis onto `to` (unit or not); identity for a zero vector.
Quat x_axis_to(const Vec& to) {
  const double n = norm(to);
  if (!(n > 1e-9)) return {0, 0, 0, 1};
  const Vec b{to.x / n, to.y / n, to.z / n};
  const Vec a{1, 0, 0};
  const double c = dot(a, b);
  if (c < -1 + 1e-9) return {0, 0, 1, 0};  // half a turn about z
  const Vec ax = cross(a, b);
  const double w = 1 + c;
  const double l = std::sqrt(w * w + dot(ax, ax));
  return {ax.x / l, ax.y / l, ax.z / l, w / l};
}

template <class Msg>
bool decode_cdr(const uint8_t* data, size_t size, Msg& msg, std::string& error) {
  try {
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(const_cast<uint8_t*>(data)), size);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
    cdr.read_encapsulation();
    msg.deserialize(cdr);
    return true;
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "CDR that does not decode";
  }
  return false;
}

Vec from(const geometry_msgs::msg::Point& p) { return {p.x(), p.y(), p.z()}; }
Vec from(const geometry_msgs::msg::Vector3& v) { return {v.x(), v.y(), v.z()}; }
Quat from(const geometry_msgs::msg::Quaternion& q) { return {q.x(), q.y(), q.z(), q.w()}; }

}  // namespace

const std::string& raw_image_idl() {
  static const std::string s = std::string(kCommonIdl) + kRawImageIdl;
  return s;
}
const std::string& point_cloud_idl() {
  static const std::string s = std::string(kCommonIdl) + kPointCloudIdl;
  return s;
}
const std::string& scene_update_idl() {
  static const std::string s = std::string(kCommonIdl) + kSceneUpdateIdl;
  return s;
}

struct CameraFrameViews::Frame {
  ajar::msg::CameraFrame msg;  // 1.2 MB: made once per reader
};

CameraFrameViews::CameraFrameViews() = default;
CameraFrameViews::~CameraFrameViews() = default;

bool CameraFrameViews::decode(const uint8_t* cdr, size_t size, std::string& error) {
  if (!frame_) frame_ = std::make_unique<Frame>();
  if (!decode_cdr(cdr, size, frame_->msg, error)) return false;
  const auto& m = frame_->msg;
  if (static_cast<uint64_t>(m.width()) * m.height() > m.depth_mm().size() || m.width() == 0) {
    error = "a " + std::to_string(m.width()) + " x " + std::to_string(m.height()) + " frame does not fit its arrays";
    return false;
  }
  return true;
}

std::string CameraFrameViews::image() const {
  const auto& m = frame_->msg;
  CdrOut o;
  time(o, m.stamp().sec(), m.stamp().nanosec());
  o.str("camera");
  o.u32(m.width());
  o.u32(m.height());
  o.str("rgb8");
  o.u32(3 * m.width());
  o.octets(m.rgb().data(), size_t{3} * m.width() * m.height());
  return o.take();
}

std::string CameraFrameViews::cloud() const {
  const auto& m = frame_->msg;
  constexpr uint32_t kStride = 16;  // x y z float32, red green blue alpha uint8
  std::vector<uint8_t> points;
  points.reserve(size_t{kStride} * (m.width() / kCloudStride + 1) * (m.height() / kCloudStride + 1));
  const bool intrinsics_ok = m.fx() > 0 && m.fy() > 0;
  for (uint32_t v = 0; intrinsics_ok && v < m.height(); v += kCloudStride) {
    for (uint32_t u = 0; u < m.width(); u += kCloudStride) {
      const size_t i = size_t{v} * m.width() + u;
      const uint16_t d = m.depth_mm()[i];
      if (d == 0) continue;  // invalid
      const float z = d * 1e-3f;
      const float xyz[3] = {static_cast<float>((u - m.cx()) * z / m.fx()), static_cast<float>((v - m.cy()) * z / m.fy()), z};
      uint8_t p[kStride];
      std::memcpy(p, xyz, 12);
      p[12] = m.rgb()[3 * i];
      p[13] = m.rgb()[3 * i + 1];
      p[14] = m.rgb()[3 * i + 2];
      p[15] = 255;
      points.insert(points.end(), p, p + kStride);
    }
  }
  CdrOut o;
  time(o, m.stamp().sec(), m.stamp().nanosec());
  o.str("world");
  pose(o, from(m.X_WC().position()), from(m.X_WC().orientation()));
  o.u32(kStride);
  struct Field {
    const char* name;
    uint32_t offset;
    uint32_t type;  // NumericType: UINT8 = 1, FLOAT32 = 7
  };
  const Field fields[] = {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"red", 12, 1}, {"green", 13, 1}, {"blue", 14, 1}, {"alpha", 15, 1}};
  o.u32(7);
  for (const Field& f : fields) {
    o.str(f.name);
    o.u32(f.offset);
    o.u32(f.type);
  }
  o.octets(points.data(), points.size());
  return o.take();
}

bool door_markers(const uint8_t* cdr, size_t size, std::string& out, std::string& error) {
  ajar::msg::DoorObservation m;
  if (!decode_cdr(cdr, size, m, error)) return false;
  CdrOut o;
  const int32_t sec = m.header().stamp().sec();
  const uint32_t nsec = m.header().stamp().nanosec();
  if (m.status() != 0) {  // NOT_FOUND: nothing to draw, take the last drawing away
    o.u32(1);
    time(o, sec, nsec);
    o.u32(1);  // ALL
    o.str("");
    o.u32(0);
    out = o.take();
    return true;
  }
  const Vec n = from(m.door_normal_W());
  const Vec handle = from(m.X_WH().position());
  const double dist = dot(n, handle) + m.door_offset();
  const Vec on_plane{handle.x - dist * n.x, handle.y - dist * n.y, handle.z - dist * n.z};
  const Vec grasp = from(m.grasp_point_W());
  const Vec approach = from(m.approach_W());
  const double an = norm(approach);
  const double back = 0.15;  // [m] the arrow ends at the grasp point
  const Vec arrow_start = an > 1e-9 ? Vec{grasp.x - back * approach.x / an, grasp.y - back * approach.y / an,
                                          grasp.z - back * approach.z / an}
                                    : grasp;

  o.u32(0);  // no deletions
  o.u32(1);  // one entity
  time(o, sec, nsec);
  o.str("world");
  o.str("door");
  o.i32(0);  // lifetime 0: until replaced
  o.u32(0);
  o.boolean(false);
  o.u32(2);  // metadata
  o.str("handle_type");
  o.str(m.handle_type());
  o.str("confidence");
  o.str(std::to_string(m.confidence()));
  o.u32(1);  // arrows: the approach
  pose(o, arrow_start, x_axis_to(approach));
  o.f64(back - 0.04);
  o.f64(0.01);
  o.f64(0.04);
  o.f64(0.025);
  color(o, {0.2, 0.9, 0.3, 1.0});
  o.u32(2);  // cubes: the door plane near the handle (local x along the normal), the handle
  pose(o, on_plane, x_axis_to(n));
  vec(o, {0.01, 0.8, 0.8});
  color(o, {0.3, 0.5, 1.0, 0.35});
  pose(o, handle, from(m.X_WH().orientation()));
  vec(o, {std::max(m.handle_length(), 0.02), 0.02, 0.02});
  color(o, {1.0, 0.55, 0.1, 1.0});
  o.u32(1);  // spheres: the grasp point
  pose(o, grasp, {0, 0, 0, 1});
  vec(o, {0.03, 0.03, 0.03});
  color(o, {0.2, 0.9, 0.3, 1.0});
  o.u32(0);  // cylinders
  o.u32(0);  // lines
  o.u32(0);  // triangles
  o.u32(1);  // texts: what perception called it
  pose(o, {handle.x, handle.y, handle.z + 0.08}, {0, 0, 0, 1});
  o.boolean(true);
  o.f64(0.05);
  o.boolean(false);
  color(o, {1, 1, 1, 1});
  char label[96];
  std::snprintf(label, sizeof label, "%s %.2f", m.handle_type().c_str(), m.confidence());
  o.str(label);
  o.u32(0);  // models
  out = o.take();
  return true;
}

}  // namespace ajar::bridge::views
