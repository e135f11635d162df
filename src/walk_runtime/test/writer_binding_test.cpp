#include <gtest/gtest.h>

#include "endpoint_key_for_test.hpp"
#include "walk_runtime/writer_binding.hpp"

using walk::runtime::EndpointKey;
using walk::runtime::WriterBinding;

namespace {
// A receive time, ms after an arbitrary origin.
WriterBinding<4>::Clock::time_point at_ms(long ms) {
  return WriterBinding<4>::Clock::time_point{} + std::chrono::milliseconds(ms);
}
}  // namespace

TEST(WriterBinding, TheFirstWriterOfAnInstanceIsTheOnlyOneHeard) {
  WriterBinding<4> binding;
  const EndpointKey topic = key(0), commander = key(1), rogue = key(2);
  EXPECT_TRUE(binding.accept(topic, commander));
  EXPECT_FALSE(binding.accept(topic, rogue));
  EXPECT_TRUE(binding.accept(topic, commander));
  EXPECT_EQ(binding.bound_instances(), 1u);
}

TEST(WriterBinding, EachInstanceHasItsOwnWriter) {
  WriterBinding<4> binding;
  const EndpointKey bump = key(10), force = key(11), bump_writer = key(1), force_writer = key(2);
  EXPECT_TRUE(binding.accept(bump, bump_writer));
  EXPECT_TRUE(binding.accept(force, force_writer));
  EXPECT_FALSE(binding.accept(bump, force_writer));  // posing as another layer
  EXPECT_FALSE(binding.accept(force, bump_writer));
}

TEST(WriterBinding, AReleasedWriterIsReplacedByTheNextOneHeard) {
  WriterBinding<4> binding;
  const EndpointKey a = key(10), b = key(11), old_writer = key(1), restarted = key(2);
  binding.accept(a, old_writer);
  binding.accept(b, old_writer);
  EXPECT_FALSE(binding.accept(a, restarted));
  binding.release(old_writer);
  EXPECT_EQ(binding.bound_instances(), 0u);
  EXPECT_TRUE(binding.accept(a, restarted));
  EXPECT_FALSE(binding.accept(a, old_writer));
}

TEST(WriterBinding, NewInstancesAreRefusedWhenEverySlotIsTaken) {
  WriterBinding<2> binding;
  EXPECT_TRUE(binding.accept(key(10), key(1)));
  EXPECT_TRUE(binding.accept(key(11), key(1)));
  EXPECT_FALSE(binding.accept(key(12), key(1)));
  EXPECT_TRUE(binding.accept(key(10), key(1)));  // the bound ones still pass
}

TEST(WriterBinding, AWriterSilentLongerThanTheSilenceIsReplaced) {
  WriterBinding<4> binding(std::chrono::milliseconds(500));
  const EndpointKey command = key(0), killed = key(1), restarted = key(2);
  EXPECT_TRUE(binding.accept(command, killed, at_ms(0)));
  // Still talking: the newcomer is refused however long the bound writer has been bound.
  EXPECT_TRUE(binding.accept(command, killed, at_ms(900)));
  EXPECT_FALSE(binding.accept(command, restarted, at_ms(1300)));
  EXPECT_EQ(binding.takeovers(), 0u);
  // Silent for more than 0.5 s (its process was killed; DDS has not noticed yet): taken over.
  EXPECT_TRUE(binding.accept(command, restarted, at_ms(1500)));
  EXPECT_EQ(binding.takeovers(), 1u);
  EXPECT_FALSE(binding.accept(command, killed, at_ms(1510)));
  EXPECT_EQ(binding.bound_instances(), 1u);
}

TEST(WriterBinding, AWriterHeardBesideTheBoundOneNeverTakesOver) {
  WriterBinding<4> binding(std::chrono::milliseconds(500));
  const EndpointKey command = key(0), real = key(1), rogue = key(2), restarted = key(3);
  EXPECT_TRUE(binding.accept(command, real, at_ms(0)));
  EXPECT_FALSE(binding.accept(command, rogue, at_ms(10)));
  EXPECT_TRUE(binding.accept(command, real, at_ms(20)));  // both talking
  // The receiver stalls (or the real writer dies): 2 s later the rogue is still refused...
  EXPECT_FALSE(binding.accept(command, rogue, at_ms(2000)));
  // ... and a writer not heard beside the bound one takes over.
  EXPECT_TRUE(binding.accept(command, restarted, at_ms(2000)));
  EXPECT_EQ(binding.takeovers(), 1u);
}

TEST(WriterBinding, ARestartedWriterRefusedBeforeTheSilenceEndsStillTakesOver) {
  WriterBinding<4> binding(std::chrono::milliseconds(500));
  const EndpointKey command = key(0), killed = key(1), restarted = key(2);
  EXPECT_TRUE(binding.accept(command, killed, at_ms(0)));
  EXPECT_FALSE(binding.accept(command, restarted, at_ms(100)));  // too soon
  EXPECT_TRUE(binding.accept(command, restarted, at_ms(600)));   // the killed one never spoke again
}
