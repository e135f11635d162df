#include "walk_control/param_doc.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace {

TEST(ParamDoc, DocsParametersMdIsTheGeneratedText) {
  std::ifstream file(std::string(WALK_SOURCE_ROOT) + "/docs/parameters.md");
  ASSERT_TRUE(file) << "docs/parameters.md is missing: walk_param_doc > docs/parameters.md";
  std::stringstream text;
  text << file.rdbuf();
  EXPECT_EQ(text.str(), walk_control::parameter_tables_markdown())
      << "docs/parameters.md is stale: walk_param_doc > docs/parameters.md";
}

TEST(ParamDoc, EveryLayerAndRowIsListed) {
  const std::string doc = walk_control::parameter_tables_markdown();
  for (const char* row : {"## force_layer", "## bump_layer", "## ankle_orientation", "## zmp_admittance",
                          "| `kp_pitch` | 1/s | 22.12 |", "| `max_angle` | rad | 0.25 | [0, 0.4] | no |"}) {
    EXPECT_NE(doc.find(row), std::string::npos) << row;
  }
}

}  // namespace
