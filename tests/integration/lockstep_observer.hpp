// The tests' names for the shared observer of emulated runs
// (components/eval/run/include/ajar/eval/lockstep_observer.hpp, also used by `ajar eval`).
#pragma once

#include "ajar/eval/lockstep_observer.hpp"
#include "e2e_support.hpp"

namespace ajar::test {
using ajar::eval::kObserverName;
using ajar::eval::Observer;
using ajar::eval::RunRecord;
using ajar::eval::seconds;
using ajar::eval::write_runnable_deployment;
}  // namespace ajar::test
