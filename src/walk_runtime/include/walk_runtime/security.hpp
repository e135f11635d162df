#pragma once
// Secure mode (docs/deployment.md), off by default: WALK_SECURITY_DIR names a directory made by
// scripts/make-certs, WALK_IDENTITY the identity in it this process speaks as. Every participant of the
// process then authenticates (PKI-DH), is held to its signed permissions (Access-Permissions) and
// encrypts (AES-GCM-GMAC), as the signed governance document says.
#include <optional>
#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace walk::runtime {

inline constexpr char kSecurityDirVariable[] = "WALK_SECURITY_DIR";
inline constexpr char kIdentityVariable[] = "WALK_IDENTITY";

// Secure mode is asked for: WALK_SECURITY_DIR is set and not empty.
bool secure_mode_requested();

// Whether speak_as() leaves an identity already given in WALK_IDENTITY.
enum class GivenIdentity { kKeep, kReplace };

// In secure mode, makes `identity` this process's WALK_IDENTITY (kKeep: unless one is given). It changes
// the environment: call it at the start of main, before any participant or thread exists.
void speak_as(const char* identity, GivenIdentity given);

struct SecurityFiles {
  std::string identity;
  std::string ca;           // identity CA and permissions CA
  std::string governance;   // signed
  std::string certificate;  // this identity's
  std::string private_key;
  std::string permissions;  // signed
};

// The files of secure mode from the environment, or nullopt when WALK_SECURITY_DIR is unset or empty.
// Throws std::runtime_error naming the variable or the missing file.
std::optional<SecurityFiles> security_from_env();

// Adds the security plugins' properties for `files` to `qos`.
void apply_security(const SecurityFiles& files, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace walk::runtime
