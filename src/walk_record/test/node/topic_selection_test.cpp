#include <gtest/gtest.h>

#include "walk_record/node/topic_selection.hpp"

using namespace walk_record::node;

TEST(Wildcard, MatchesLikeAShellGlobAcrossSlashes) {
  struct Case {
    const char* pattern;
    const char* topic;
    bool matches;
  };
  for (const Case& c :
       {Case{"walk/sensor/state", "walk/sensor/state", true}, Case{"walk/sensor/state", "walk/sensor/stat", false},
        Case{"walk/sensor/stat", "walk/sensor/state", false}, Case{"*", "", true}, Case{"*", "walk/node/status", true},
        Case{"walk/*", "walk/node/status", true}, Case{"walk/*/status", "walk/node/status", true},
        Case{"walk/*/status", "walk/launcher/status", true}, Case{"walk/*/status", "walk/node/reply", false},
        Case{"*state*", "walk/sensor/state", true}, Case{"a*b*c", "aXXbYYbZc", true}, Case{"a*b*c", "aXXbYYbZ", false},
        Case{"**a", "a", true}}) {
    EXPECT_EQ(wildcard_match(c.pattern, c.topic), c.matches) << c.pattern << " ~ " << c.topic;
  }
}

TEST(TopicSelection, AllowThenBlock) {
  EXPECT_EQ(TopicSelection().of_system().size(), walk::topics::all().size());
  const TopicSelection control({"walk/*"}, {"walk/node/*", "walk/launcher/*"});
  EXPECT_TRUE(control.selected("walk/sensor/state"));
  EXPECT_FALSE(control.selected("walk/node/status"));
  EXPECT_FALSE(control.selected("walk/launcher/status"));
  EXPECT_FALSE(control.selected("other/topic"));
  const auto topics = control.of_system();
  std::size_t expected = 0;  // the system's topics outside walk/node/ and walk/launcher/
  for (const auto& info : walk::topics::all()) {
    expected += info.topic.rfind("walk/node/", 0) != 0 && info.topic.rfind("walk/launcher/", 0) != 0;
  }
  ASSERT_GE(expected, 6u);
  ASSERT_EQ(topics.size(), expected);
  EXPECT_EQ(topics.front().topic, "walk/sensor/state");
  EXPECT_TRUE(TopicSelection({}, {"walk/sim/*"}).selected("walk/sensor/state"));
  EXPECT_FALSE(TopicSelection({}, {"walk/sim/*"}).selected("walk/sim/ground_truth"));
}

TEST(TopicSelection, SplitList) {
  EXPECT_EQ(split_list("a,b,,c"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(split_list(""), std::vector<std::string>{});
  EXPECT_EQ(split_list("walk/*"), std::vector<std::string>{"walk/*"});
}
