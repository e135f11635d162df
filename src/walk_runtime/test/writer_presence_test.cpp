#include <gtest/gtest.h>

#include "endpoint_key_for_test.hpp"
#include "walk_runtime/writer_presence.hpp"

using walk::runtime::WriterPresence;

TEST(WriterPresence, AMatchedWriterIsPresentBeforeAnyLivelinessNews) {
  WriterPresence presence;
  EXPECT_EQ(presence.present(), 0);
  presence.on_matched(key(1));
  EXPECT_EQ(presence.present(), 1);
  presence.on_matched(key(1));  // reported twice: still one writer
  EXPECT_EQ(presence.present(), 1);
}

TEST(WriterPresence, ALostWriterIsAbsentUntilAliveAgain) {
  WriterPresence presence;
  presence.on_matched(key(1));
  presence.on_matched(key(2));
  presence.on_lost(key(1));  // SIGSTOPped: liveliness lost, still matched
  EXPECT_EQ(presence.present(), 1);
  EXPECT_EQ(presence.matched(), 2);
  presence.on_alive(key(1));  // SIGCONT
  EXPECT_EQ(presence.present(), 2);
}

TEST(WriterPresence, AnUnmatchedWriterIsForgotten) {
  WriterPresence presence;
  presence.on_matched(key(1));
  presence.on_lost(key(1));
  presence.on_unmatched(key(1));
  EXPECT_EQ(presence.matched(), 0);
  presence.on_lost(key(1));  // late news of a writer already gone changes nothing
  EXPECT_EQ(presence.matched(), 0);
  EXPECT_EQ(presence.present(), 0);
}

TEST(WriterPresence, AliveNewsBeforeTheMatchCountsTheWriterOnce) {
  WriterPresence presence;
  presence.on_alive(key(3));
  presence.on_matched(key(3));
  EXPECT_EQ(presence.present(), 1);
  EXPECT_EQ(presence.matched(), 1);
}
