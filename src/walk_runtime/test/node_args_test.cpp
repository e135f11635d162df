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
  EXPECT_FALSE(options.check_config);
  const char* check[] = {"walk_x", "--check-config"};
  EXPECT_TRUE(walk::runtime::parse_node_args(2, check, "default").check_config);
}

TEST(NodeArgs, UnknownAndIncompleteOptionsExitWithTheSharedErrorShape) {
  const char* unknown[] = {"walk_x", "--bogus"};
  EXPECT_EXIT(walk::runtime::parse_node_args(2, unknown, "n"), testing::ExitedWithCode(2),
              "walk_x: error: .*--bogus.*\nRun with --help for more information.");
  const char* incomplete[] = {"walk_x", "--config"};
  EXPECT_EXIT(walk::runtime::parse_node_args(2, incomplete, "n"), testing::ExitedWithCode(2),
              "walk_x: error: --config");
  const char* bad_set[] = {"walk_x", "--set", "no_equals_sign"};
  EXPECT_EXIT(walk::runtime::parse_node_args(3, bad_set, "n"), testing::ExitedWithCode(2), "walk_x: error: --set");
  const char* long_name[] = {"walk_x", "--name", "a_name_of_thirty_two_characters_"};
  EXPECT_EXIT(walk::runtime::parse_node_args(3, long_name, "n"), testing::ExitedWithCode(2), "1 to 31 characters");
}

TEST(NodeArgs, HelpListsEveryOptionAndExitsZero) {
  const char* help[] = {"walk_x", "--help"};
  EXPECT_EXIT(walk::runtime::parse_node_args(2, help, "n"), testing::ExitedWithCode(0),
              "");  // the text goes to stdout; checked through the real executables in the CLI system test
  const char* version[] = {"walk_x", "--version"};
  EXPECT_EXIT(walk::runtime::parse_node_args(2, version, "n"), testing::ExitedWithCode(0), "");
}
