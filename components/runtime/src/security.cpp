#include "ajar/runtime/security.hpp"

#include <cstdlib>
#include <filesystem>

#include "ajar/runtime/config.hpp"

namespace ajar::runtime {

namespace fs = std::filesystem;

SecurityPlan security_plan_in(const std::string& keys_dir, const std::string& identity, const std::string& what) {
  const fs::path dir = fs::absolute(keys_dir);
  SecurityPlan plan;
  plan.identity = identity;
  plan.identity_ca = (dir / "identity_ca.pem").string();
  plan.permissions_ca = (dir / "permissions_ca.pem").string();
  plan.governance = (dir / "governance.p7s").string();
  plan.certificate = (dir / identity / "cert.pem").string();
  plan.private_key = (dir / identity / "key.pem").string();
  plan.permissions = (dir / identity / "permissions.p7s").string();
  for (const std::string* file : {&plan.identity_ca, &plan.permissions_ca, &plan.governance, &plan.certificate,
                                  &plan.private_key, &plan.permissions}) {
    if (!fs::exists(*file)) {
      throw ConfigError(what + ": DDS-Security: no " + *file + " for identity '" + identity +
                        "' (make the keys: deployments/secure/make_keys.sh DEPLOYMENT " + dir.string() +
                        ", or set " + kKeysDirEnvironment + " to where they are)");
    }
  }
  return plan;
}

SecurityPlan security_plan(const ajar::config::Deployment& deployment, const std::string& identity,
                           const std::string& path) {
  if (!deployment.has_security() || deployment.security().keys_dir().empty()) return {};
  const char* env = std::getenv(kKeysDirEnvironment);
  const std::string dir = env != nullptr && *env != '\0' ? std::string(env)
                                                         : resolve_relative_to(path, deployment.security().keys_dir());
  return security_plan_in(dir, identity, path);
}

std::vector<std::pair<std::string, std::string>> security_properties(const SecurityPlan& plan) {
  if (!plan.enabled()) return {};
  const std::string pki = "dds.sec.auth.builtin.PKI-DH.";
  const std::string ac = "dds.sec.access.builtin.Access-Permissions.";
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {pki + "identity_ca", "file://" + plan.identity_ca},
      {pki + "identity_certificate", "file://" + plan.certificate},
      {pki + "private_key", "file://" + plan.private_key},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {ac + "permissions_ca", "file://" + plan.permissions_ca},
      {ac + "governance", "file://" + plan.governance},
      {ac + "permissions", "file://" + plan.permissions},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

}  // namespace ajar::runtime
