#include "walk_runtime/security.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

using walk::runtime::security_from_env;

namespace {

// A secure-mode directory with the files scripts/make-certs writes (contents do not matter here).
class SecurityEnv : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("walk_security_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_ / "operator");
    for (const char* file : {"ca.pem", "governance.smime", "operator/cert.pem", "operator/key.pem"}) {
      std::ofstream(dir_ / file) << "x";
    }
  }
  void TearDown() override {
    std::filesystem::remove_all(dir_);
    unsetenv("WALK_SECURITY_DIR");
    unsetenv("WALK_IDENTITY");
  }
  std::string message() {
    try {
      security_from_env();
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

}  // namespace

TEST_F(SecurityEnv, OffWithoutTheDirectory) {
  unsetenv("WALK_SECURITY_DIR");
  EXPECT_FALSE(security_from_env().has_value());
  setenv("WALK_SECURITY_DIR", "", 1);
  EXPECT_FALSE(security_from_env().has_value());
}

TEST_F(SecurityEnv, AnIdentityMustBeNamed) {
  setenv("WALK_SECURITY_DIR", dir_.c_str(), 1);
  unsetenv("WALK_IDENTITY");
  EXPECT_NE(message().find("WALK_IDENTITY must name an identity"), std::string::npos) << message();
  setenv("WALK_IDENTITY", "../operator", 1);
  EXPECT_NE(message().find("WALK_IDENTITY must name an identity"), std::string::npos)
      << "no path outside the directory";
}

TEST_F(SecurityEnv, AMissingFileIsNamed) {
  setenv("WALK_SECURITY_DIR", dir_.c_str(), 1);
  setenv("WALK_IDENTITY", "operator", 1);
  const std::string text = message();
  EXPECT_NE(text.find("identity operator's signed permissions"), std::string::npos) << text;
  EXPECT_NE(text.find("operator/permissions.smime"), std::string::npos) << text;
  setenv("WALK_IDENTITY", "commander", 1);
  EXPECT_NE(message().find("identity commander's certificate"), std::string::npos) << message();
}

TEST_F(SecurityEnv, EveryPluginIsConfigured) {
  std::ofstream(dir_ / "operator/permissions.smime") << "x";
  setenv("WALK_SECURITY_DIR", dir_.c_str(), 1);
  setenv("WALK_IDENTITY", "operator", 1);
  const auto files = security_from_env();
  ASSERT_TRUE(files.has_value());
  EXPECT_EQ(files->identity, "operator");
  eprosima::fastdds::dds::DomainParticipantQos qos;
  walk::runtime::apply_security(*files, qos);
  std::map<std::string, std::string> properties;
  for (const auto& p : qos.properties().properties()) properties[p.name()] = p.value();
  EXPECT_EQ(properties["dds.sec.auth.plugin"], "builtin.PKI-DH");
  EXPECT_EQ(properties["dds.sec.access.plugin"], "builtin.Access-Permissions");
  EXPECT_EQ(properties["dds.sec.crypto.plugin"], "builtin.AES-GCM-GMAC");
  EXPECT_EQ(properties["dds.sec.access.builtin.Access-Permissions.permissions"],
            "file://" + (dir_ / "operator/permissions.smime").string());
}

TEST_F(SecurityEnv, SpeakAsSetsTheIdentityOnlyInSecureMode) {
  unsetenv("WALK_SECURITY_DIR");
  walk::runtime::speak_as("launcher", walk::runtime::GivenIdentity::kReplace);
  EXPECT_EQ(std::getenv("WALK_IDENTITY"), nullptr) << "secure mode off: nothing set";
  setenv("WALK_SECURITY_DIR", dir_.c_str(), 1);
  walk::runtime::speak_as("launcher", walk::runtime::GivenIdentity::kKeep);
  EXPECT_STREQ(std::getenv("WALK_IDENTITY"), "launcher");
  walk::runtime::speak_as("sim", walk::runtime::GivenIdentity::kKeep);
  EXPECT_STREQ(std::getenv("WALK_IDENTITY"), "launcher") << "kKeep leaves a given identity";
  walk::runtime::speak_as("sim", walk::runtime::GivenIdentity::kReplace);
  EXPECT_STREQ(std::getenv("WALK_IDENTITY"), "sim");
}
