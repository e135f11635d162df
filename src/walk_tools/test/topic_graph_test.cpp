// The QoS text of walkctl topic info, read from the QoS the writers are created with.
#include <gtest/gtest.h>

#include "walk_tools/topic_graph.hpp"

using walk::runtime::QosProfile;
using walk::tools::qos_text;

TEST(QosText, EachProfileAsItsWritersAreCreated) {
  EXPECT_EQ(qos_text(QosProfile::kControlLoop),
            "control loop: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 32, deadline 1 s, liveliness AUTOMATIC 0.5 s");
  EXPECT_EQ(qos_text(QosProfile::kState),
            "state (latched): RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1, liveliness AUTOMATIC 0.5 s");
  EXPECT_EQ(qos_text(QosProfile::kEvent), "event: RELIABLE, VOLATILE, KEEP_LAST 64");
}
