#include "ajar/monitor/types.hpp"

#include <cstdio>

namespace ajar::monitor {

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::kSuccess: return "SUCCESS";
    case EventKind::kFail: return "FAIL";
    case EventKind::kPartial: return "PARTIAL";
    case EventKind::kSlip: return "SLIP";
    case EventKind::kLocked: return "LOCKED";
    case EventKind::kBlocked: return "BLOCKED";
    case EventKind::kWrongDirection: return "WRONG_DIRECTION";
    case EventKind::kSensorLost: return "SENSOR_LOST";
    case EventKind::kComponentLost: return "COMPONENT_LOST";
  }
  return "?";
}

bool active(Phase p) { return p != Phase::kIdle && p != Phase::kDone && p != Phase::kFailed; }
bool acting(Phase p) { return p == Phase::kOperateHandle || p == Phase::kOpen || p == Phase::kCheck; }

std::string format_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

}  // namespace ajar::monitor
