#include <gtest/gtest.h>

#include "walk_runtime/node_args.hpp"

TEST(NodeArgs, ParsesEveryOption) {
  const char* argv[] = {"walk_x", "--name", "bump", "--config", "config/a.yaml", "--set", "gains.kp=1", "--inactive"};
  const auto options = walk::runtime::parse_node_args(8, argv, "default");
  EXPECT_EQ(options.name, "bump");
  EXPECT_EQ(options.config_path, "config/a.yaml");
  ASSERT_EQ(options.overrides.size(), 1u);
  EXPECT_EQ(options.overrides[0].key_path, "gains.kp");
  EXPECT_FALSE(options.start_active);
}

TEST(NodeArgs, UnknownAndIncompleteOptionsAreErrors) {
  const char* unknown[] = {"walk_x", "--bogus"};
  EXPECT_THROW(walk::runtime::parse_node_args(2, unknown, "n"), std::invalid_argument);
  const char* incomplete[] = {"walk_x", "--config"};
  EXPECT_THROW(walk::runtime::parse_node_args(2, incomplete, "n"), std::invalid_argument);
}
