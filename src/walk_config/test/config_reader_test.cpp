#include <gtest/gtest.h>

#include <string>

#include <yaml-cpp/yaml.h>

#include "walk_config/config_reader.hpp"
#include "walk_config/overrides.hpp"
#include "walk_config/robot_description_key.hpp"

using walk::config::ConfigError;
using walk::config::ConfigReader;

namespace {

const std::string kGood = "test/data/good.yaml";

// Runs `body` and returns the ConfigError message it throws ("" when it throws none).
template <class F>
std::string error_of(F body) {
  try {
    body();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigReader, ReadsEveryKindOfValue) {
  const auto cfg = ConfigReader::load(kGood);
  EXPECT_EQ(cfg.text("name"), "force_layer");
  EXPECT_EQ(cfg.integer("rate_hz", 1, 1000), 200);
  EXPECT_TRUE(cfg.flag("enabled"));
  const auto gains = cfg.section("gains");
  EXPECT_DOUBLE_EQ(gains.number("kp", 0, 1e-3), 5e-5);
  EXPECT_DOUBLE_EQ(gains.number_or("kr", 7.0, 0, 10), 1.0);
  EXPECT_DOUBLE_EQ(gains.number_or("ki", 7.0, 0, 10), 7.0);
  EXPECT_EQ(cfg.numbers("limits", 3, 0, 1).at(2), 0.3);
  const auto obstacles = cfg.sections("obstacles");
  ASSERT_EQ(obstacles.size(), 2u);
  EXPECT_EQ(obstacles[1].choice("kind", {"box", "wedge"}), "wedge");
}

TEST(ConfigReader, OutOfRangeNamesFileKeyAndExpectation) {
  const auto cfg = ConfigReader::load(kGood);
  const std::string msg = error_of([&] { cfg.section("gains").number("kr", 0, 0.5); });
  EXPECT_EQ(msg, kGood + ": gains.kr: expected a number in [0, 0.5], got \"1.0\"");
}

TEST(ConfigReader, WrongTypeAndMissingKeyAreNamed) {
  const auto cfg = ConfigReader::load(kGood);
  EXPECT_EQ(error_of([&] { cfg.number("name", 0, 1); }),
            kGood + ": name: expected a number in [0, 1], got \"force_layer\"");
  EXPECT_EQ(error_of([&] { cfg.text("missing"); }), kGood + ": missing: missing (required key)");
  EXPECT_EQ(error_of([&] { cfg.numbers("limits", 2, 0, 1); }),
            kGood + ": limits: expected a list of 2 numbers in [0, 1], got a list of 3");
  EXPECT_NE(error_of([&] {
              cfg.sections("obstacles")[0].choice("kind", {"wedge"});
            }).find("obstacles[0].kind: expected one of wedge"),
            std::string::npos);
}

TEST(ConfigReader, AFlagIsTrueFalseOrOneZeroAndNothingElse) {
  const ConfigReader cfg(YAML::Load("a: true\nb: 0\nc: 1\nd: 2\ne: 0.5"), "flags.yaml");
  EXPECT_TRUE(cfg.flag("a"));
  EXPECT_FALSE(cfg.flag("b"));
  EXPECT_TRUE(cfg.flag("c"));
  EXPECT_EQ(error_of([&] { cfg.flag("d"); }), "flags.yaml: d: expected true or false (or 1 / 0), got \"2\"");
  EXPECT_NE(error_of([&] { cfg.flag("e"); }), "");
}

TEST(ConfigReader, UnknownKeysAreRejected) {
  const auto cfg = ConfigReader::load(kGood);
  cfg.text("name");
  cfg.flag("enabled");
  const std::string msg = error_of([&] { cfg.finish(); });
  EXPECT_NE(msg.find("unknown key(s): rate_hz, gains, limits, obstacles"), std::string::npos) << msg;
}

// Found by fuzzing: a key that is not text made finish() throw yaml-cpp's "bad conversion", which
// names neither the file nor the key.
TEST(ConfigReader, AKeyThatIsNotTextIsAnUnknownKey) {
  const ConfigReader cfg(YAML::Load("[a, b]: 1\nname: x\n"), "odd.yaml");
  cfg.text("name");
  EXPECT_EQ(error_of([&] { cfg.finish(); }), "odd.yaml: unknown key(s): a list of 2 as a key");
}

// Found by fuzzing: of two equal keys the first was read and the second silently ignored.
TEST(ConfigReader, AKeyGivenTwiceIsAnError) {
  const ConfigReader cfg(YAML::Load("gains: {kp: 1, kp: 2}\n"), "twice.yaml");
  const ConfigReader gains = cfg.section("gains");
  EXPECT_EQ(gains.number("kp", 0, 10), 1.0);
  EXPECT_EQ(error_of([&] { gains.finish(); }), "twice.yaml: gains.kp: given twice");
}

TEST(ConfigReader, MalformedAndAbsentFilesAreNamed) {
  EXPECT_NE(error_of([] { ConfigReader::load("test/data/broken.yaml"); }).find("test/data/broken.yaml: not valid YAML"),
            std::string::npos);
  EXPECT_EQ(error_of([] { ConfigReader::load("test/data/none.yaml"); }), "test/data/none.yaml: cannot open the file");
  // Found by fuzzing (an include: of "."): reading a directory threw std::ios_base::failure.
  EXPECT_EQ(error_of([] { ConfigReader::load("test/data"); }), "test/data: is a directory, expected a YAML file");
}

TEST(Overrides, SetNestedValuesBeforeValidation) {
  const char* argv[] = {"prog", "--set", "gains.kr=0.25", "--set=gains.new.deep=3", "--set", "name=other"};
  const auto overrides = walk::config::overrides_from_args(6, argv);
  ASSERT_EQ(overrides.size(), 3u);
  const auto cfg = ConfigReader::load(kGood, overrides);
  EXPECT_DOUBLE_EQ(cfg.section("gains").number("kr", 0, 1), 0.25);
  EXPECT_EQ(cfg.section("gains").section("new").integer("deep", 0, 9), 3);
  EXPECT_EQ(cfg.text("name"), "other");
  // An override is validated like the file: out of range is still an error.
  const auto bad = ConfigReader::load(kGood, {walk::config::parse_override("rate_hz=5000")});
  EXPECT_NE(error_of([&] { bad.integer("rate_hz", 1, 1000); }).find("rate_hz: expected an integer in [1, 1000]"),
            std::string::npos);
}

TEST(Overrides, MalformedItemsAreRejected) {
  EXPECT_NE(error_of([] { walk::config::parse_override("novalue"); }).find("expected key.path=value"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              ConfigReader::load(kGood, {walk::config::parse_override("name.sub=1")});
            }).find("name is not a mapping"),
            std::string::npos);
}

TEST(RobotDescriptionKey, TheDefaultUrdfUnlessTheConfigNamesOneAndTheKeyCountsAsRead) {
  const ConfigReader none(YAML::Load("{}"), "none.yaml");
  EXPECT_EQ(walk::config::robot_description_path(none), walk::config::kDefaultRobotDescriptionPath);
  const ConfigReader named(YAML::Load("{urdf: robots/other.urdf, robot_description: robots/rec.urdf}"), "named.yaml");
  EXPECT_EQ(walk::config::robot_description_path(named), "robots/other.urdf");
  EXPECT_EQ(walk::config::robot_description_path(named, "robot_description"), "robots/rec.urdf");
  EXPECT_NO_THROW(named.finish());  // both keys read: not refused as unknown
}

}  // namespace
