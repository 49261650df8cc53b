// A test's own DDS participant on the project's QoS profiles (deployments/qos/ajar_qos.xml of the
// source tree), in the test's own domain.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "ajar/runtime/participant.hpp"
#include "process.hpp"

namespace ajar::test {

inline std::unique_ptr<ajar::runtime::Participant> test_participant(uint32_t domain, const std::string& name) {
  ajar::runtime::ParticipantOptions o;
  o.domain_id = domain;
  o.qos_file = source_dir() + "/deployments/qos/ajar_qos.xml";
  o.name = name;
  return std::make_unique<ajar::runtime::Participant>(o);
}

}  // namespace ajar::test
