// The variants the monitor tests script, typed as task/status carries them.
#pragma once

#include "ajar/task/vocabulary.hpp"

namespace ajar::monitor::test {

using task::Direction;
using task::Side;
inline constexpr task::VariantId kPushLeft{Direction::kPush, Side::kLeft};
inline constexpr task::VariantId kPushRight{Direction::kPush, Side::kRight};
inline constexpr task::VariantId kPullUp{Direction::kPull, Side::kUp};
inline constexpr task::VariantId kPullDown{Direction::kPull, Side::kDown};
inline constexpr task::VariantId kPullNone{Direction::kPull, Side::kNone};

}  // namespace ajar::monitor::test
