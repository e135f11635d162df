// The keys every sensor driver's config shares, read once (driver_process.hpp), and the tick stamp.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "walk_runtime/driver_process.hpp"

namespace walk::runtime {
namespace {

config::ConfigReader reader(const std::string& yaml) { return config::ConfigReader(YAML::Load(yaml), "driver.yaml"); }

std::string error_of(const std::string& yaml) {
  try {
    read_driver_keys(reader(yaml), 200);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(DriverKeys, DefaultsAreTheLockstepProtocol) {
  const auto cfg = reader("{}");
  const DriverProcessConfig c = read_driver_keys(cfg, 500);
  cfg.finish();
  EXPECT_EQ(c.ticks.timing, Timing::kLockstep);
  EXPECT_EQ(c.ticks.control_rate_hz, 500);
  EXPECT_DOUBLE_EQ(c.ticks.republish_period_s, 2.0);
  EXPECT_EQ(c.ticks.hold_after_missed_ticks, 20);
  EXPECT_EQ(c.start_after_readers, 0);
  EXPECT_EQ(c.lockstep.window_ticks, 8);
}

TEST(DriverKeys, EveryKeyIsRead) {
  const auto cfg = reader(
      "timing: realtime\nrepublish_period_s: 0.5\nstart_after_readers: 3\n"
      "lockstep: {roll_call_timeout_s: 10, roll_call_launcher_wait_s: 1, recorder_window_ticks: 4}\n"
      "realtime: {hold_after_missed_ticks: 7}\n");
  const DriverProcessConfig c = read_driver_keys(cfg, 200);
  cfg.finish();  // nothing left unread
  EXPECT_EQ(c.ticks.timing, Timing::kRealtime);
  EXPECT_DOUBLE_EQ(c.ticks.republish_period_s, 0.5);
  EXPECT_EQ(c.start_after_readers, 3);
  EXPECT_DOUBLE_EQ(c.lockstep.roll_call_timeout_s, 10.0);
  EXPECT_DOUBLE_EQ(c.lockstep.launcher_wait_s, 1.0);
  EXPECT_EQ(c.lockstep.window_ticks, 4);
  EXPECT_EQ(c.ticks.hold_after_missed_ticks, 7);
}

TEST(DriverKeys, BadValuesNameFileKeyAndExpectation) {
  EXPECT_NE(error_of("timing: fast").find("driver.yaml: timing"), std::string::npos);
  EXPECT_NE(error_of("lockstep: {recorder_window_ticks: 99}").find("driver.yaml: lockstep.recorder_window_ticks"),
            std::string::npos);
  EXPECT_NE(error_of("realtime: 3").find("expected a mapping"), std::string::npos);
  EXPECT_NE(error_of("lockstep: {window: 4}").find("lockstep.window"), std::string::npos);
}

TEST(TickStamp, IsTickOverRate) {
  const auto stamp = tick_stamp(7, 200);
  EXPECT_EQ(stamp.tick(), 7u);
  EXPECT_EQ(stamp.time_s(), 7.0 / 200.0);
  EXPECT_EQ(tick_stamp(123456789, 1000).time_s(), 123456.789);
}

}  // namespace
}  // namespace walk::runtime
