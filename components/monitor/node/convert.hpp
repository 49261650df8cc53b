// task/status as the monitor core reads it: the typed fields of the sample (the vocabulary's
// numbers), never its display strings.
#pragma once

#include "ajar/TaskStatus.h"
#include "ajar/monitor/types.hpp"

namespace ajar::monitor {

TaskView from_msg(const ajar::msg::TaskStatus& s);

}  // namespace ajar::monitor
