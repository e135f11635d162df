// The layer registry both the per-layer executables and walk_layer_container run from.
#include <gtest/gtest.h>

#include "walk_controllers/layers.hpp"

namespace walk_controllers {
namespace {

TEST(Layers, FoundByNameExecutableOrPathAndEachMakesAnAdapter) {
  EXPECT_EQ(layer_kinds().size(), 4u);
  for (const LayerKind& kind : layer_kinds()) {
    EXPECT_EQ(find_layer(kind.name), &kind);
    EXPECT_EQ(find_layer(kind.executable), &kind);
    EXPECT_EQ(find_layer(std::string("install/bin/") + kind.executable), &kind);
    EXPECT_NE(kind.make(), nullptr) << kind.name;
  }
  EXPECT_EQ(find_layer("walk_commander"), nullptr);
  EXPECT_EQ(find_layer(""), nullptr);
}

}  // namespace
}  // namespace walk_controllers
