// DDS-Security for a participant, from the deployment's `security { keys_dir }`
// (idl/config/deployment.proto, Security; README "Security (DDS-Security)"). No DDS here:
// Participant and GraphMonitor put security_properties() on their participant QoS.
//
// Fast DDS 2.9.1's built-in plugins: builtin.PKI-DH (the participant proves it holds the key of
// a certificate the identity CA signed), builtin.Access-Permissions (the governance says what is
// protected; the permissions, both signed by the permissions CA, say which topics this identity
// may publish and read), builtin.AES-GCM-GMAC (samples, discovery and liveliness encrypted as the
// governance says). A participant with security on meets only participants that authenticate
// with the same CAs and governance; others it never discovers.
//
// Files, in keys_dir (made by deployments/secure/make_keys.sh):
//   identity_ca.pem, permissions_ca.pem, governance.p7s      shared by every participant
//   <identity>/cert.pem, <identity>/key.pem, <identity>/permissions.p7s
// <identity> is the component's name; `ajar topics` joins as kToolsIdentity (reads everything,
// publishes nothing).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "config/deployment.pb.h"

namespace ajar::runtime {

/// The identity of the read-only tools (`ajar topics`) on a secure deployment.
inline constexpr char kToolsIdentity[] = "ajar_tools";
/// Takes the place of the deployment's keys_dir when set (keys made elsewhere, e.g. by a test).
inline constexpr char kKeysDirEnvironment[] = "AJAR_KEYS_DIR";

struct SecurityPlan {
  std::string identity;  // empty = security off
  // Absolute paths of the files (see the layout above).
  std::string identity_ca, certificate, private_key;
  std::string permissions_ca, governance, permissions;
  bool enabled() const { return !identity.empty(); }
};

/// The files of `identity` in keys_dir (or AJAR_KEYS_DIR). Off when the deployment has no
/// security block. Throws ConfigError("PATH: what (what to do)") when a file is missing.
SecurityPlan security_plan(const ajar::config::Deployment& deployment, const std::string& identity,
                           const std::string& path);

/// The same with keys in `keys_dir` directly (tests; the tools).
SecurityPlan security_plan_in(const std::string& keys_dir, const std::string& identity, const std::string& what);

/// Fast DDS participant properties (name, value) that turn the plan on; empty when it is off.
std::vector<std::pair<std::string, std::string>> security_properties(const SecurityPlan& plan);

}  // namespace ajar::runtime
