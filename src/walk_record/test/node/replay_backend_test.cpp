// The replay back-end without processes: recorded ticks served one per step, restamped, then the end.
#include "walk_record/node/replay_backend.hpp"

#include <gtest/gtest.h>

namespace walk_record::node {
namespace {

RecordedTicks three_ticks() {
  RecordedTicks ticks;
  for (std::uint64_t k = 0; k < 3; ++k) {
    walk::msg::SensorState s;
    s.stamp(walk::runtime::tick_stamp(40 + k, 200));
    s.joint_position()[0] = 0.1 * static_cast<double>(k);
    ticks.sensor.push_back(s);
  }
  ticks.control_rate_hz = 200;
  return ticks;
}

TEST(ReplayBackend, ServesTheRecordedTicksInOrderWithTheDriversStampThenEnds) {
  ReplayBackend backend(three_ticks());
  backend.start();
  walk::msg::SensorState sensor;
  walk::msg::GroundTruth truth;
  std::string why;
  for (std::uint64_t k = 0; k < 3; ++k) {
    if (k > 0) ASSERT_EQ(backend.step(why), walk::runtime::DriverBackend::StepResult::kOk);
    backend.read(walk::runtime::tick_stamp(k, 200), sensor, truth);
    EXPECT_EQ(sensor.stamp().tick(), k) << "the n-th recorded tick is replayed as tick n";
    EXPECT_EQ(truth.stamp().tick(), k) << "no recorded ground truth: an empty one, stamped";
    EXPECT_DOUBLE_EQ(sensor.joint_position()[0], 0.1 * static_cast<double>(k));
  }
  EXPECT_EQ(backend.step(why), walk::runtime::DriverBackend::StepResult::kEnded);
  EXPECT_EQ(why, "the recording ended");
  backend.start();  // from the first tick again
  backend.read(walk::runtime::tick_stamp(0, 200), sensor, truth);
  EXPECT_DOUBLE_EQ(sensor.joint_position()[0], 0.0);
}

TEST(ReplayBackend, ARecordingThatIsNotThereIsAnErrorNamingIt) {
  try {
    read_recorded_ticks("/nonexistent/run.mcap");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/run.mcap"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace walk_record::node
