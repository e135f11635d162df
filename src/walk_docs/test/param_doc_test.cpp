#include "walk_docs/parameters_doc.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace {

TEST(ParamDoc, DocsParametersMdIsTheGeneratedText) {
  std::ifstream file(std::string(WALK_SOURCE_ROOT) + "/docs/parameters.md");
  ASSERT_TRUE(file) << "docs/parameters.md is missing: walk_param_doc > docs/parameters.md";
  std::stringstream text;
  text << file.rdbuf();
  EXPECT_EQ(text.str(), walk_docs::parameters_markdown())
      << "docs/parameters.md is stale: walk_param_doc > docs/parameters.md";
}

TEST(ParamDoc, EveryProcessAndRowIsListed) {
  const std::string doc = walk_docs::parameters_markdown();
  for (const char* row :
       {"## force_layer", "## bump_layer", "## ankle_orientation", "## zmp_admittance", "## commander", "## planner",
        "## simulator: sensor noise", "| `bump_quantisation_m` | m | 0.000357143 |", "## simulator: uneven floor",
        "| `step_time_s` | s | 0.9 | [0.2, 5] | no |", "| `soft_reach_band_m` | m | 0.004 | [0, 0.05] | no |",
        "| `kp_pitch` | 1/s | 22.12 |", "| `max_angle` | rad | 0.25 | [0, 0.4] | no |"}) {
    EXPECT_NE(doc.find(row), std::string::npos) << row;
  }
}

}  // namespace
