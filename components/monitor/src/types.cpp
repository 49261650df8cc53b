#include "ajar/monitor/types.hpp"

#include <cstdio>

namespace ajar::monitor {

bool acting(Phase p) { return p == Phase::kOperateHandle || p == Phase::kOpen || p == Phase::kCheck; }

std::string format_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

}  // namespace ajar::monitor
