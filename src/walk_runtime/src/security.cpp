#include "walk_runtime/security.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace walk::runtime {
namespace {

std::string env(const char* name) {
  const char* value = std::getenv(name);
  return value == nullptr ? std::string() : std::string(value);
}

std::string existing(const std::filesystem::path& path, const std::string& what) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("secure mode: " + what + " " + path.string() +
                             " does not exist (made by scripts/make-certs WALK_SECURITY_DIR)");
  }
  return std::filesystem::absolute(path).string();
}

std::string uri(const std::string& path) { return "file://" + path; }

}  // namespace

bool secure_mode_requested() { return !env(kSecurityDirVariable).empty(); }

void speak_as(const char* identity, GivenIdentity given) {
  if (secure_mode_requested()) setenv(kIdentityVariable, identity, given == GivenIdentity::kReplace ? 1 : 0);
}

std::optional<SecurityFiles> security_from_env() {
  if (!secure_mode_requested()) return std::nullopt;
  const std::string dir = env(kSecurityDirVariable);
  SecurityFiles files;
  files.identity = env(kIdentityVariable);
  if (files.identity.empty() || files.identity.find('/') != std::string::npos) {
    throw std::runtime_error("secure mode (WALK_SECURITY_DIR=" + dir +
                             "): WALK_IDENTITY must name an identity of that directory (e.g. operator), got \"" +
                             files.identity + "\"");
  }
  const std::filesystem::path base(dir);
  const std::filesystem::path own = base / files.identity;
  files.ca = existing(base / "ca.pem", "the CA certificate");
  files.governance = existing(base / "governance.smime", "the signed governance");
  files.certificate = existing(own / "cert.pem", "identity " + files.identity + "'s certificate");
  files.private_key = existing(own / "key.pem", "identity " + files.identity + "'s private key");
  files.permissions = existing(own / "permissions.smime", "identity " + files.identity + "'s signed permissions");
  return files;
}

void apply_security(const SecurityFiles& files, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  auto& properties = qos.properties().properties();
  const auto add = [&](const std::string& name, const std::string& value) { properties.emplace_back(name, value); };
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(files.ca));
  add("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(files.certificate));
  add("dds.sec.auth.builtin.PKI-DH.private_key", uri(files.private_key));
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(files.ca));
  add("dds.sec.access.builtin.Access-Permissions.governance", uri(files.governance));
  add("dds.sec.access.builtin.Access-Permissions.permissions", uri(files.permissions));
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace walk::runtime
