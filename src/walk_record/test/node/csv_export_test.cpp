// Field flattening and the CSV files of a recording.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../../bench/bench_samples.hpp"
#include "node_test_support.hpp"
#include "walk_record/mcap_writer.hpp"
#include "walk_record/node/csv_export.hpp"

using namespace walk_record::node;
using walk::fields::flatten_message;
namespace bench = walk_record::bench;
namespace mcap = walk_record::mcap;

namespace {

std::string cell(const FlatRow& row, const std::string& name) {
  for (const auto& c : row.cells) {
    if (c.first == name) return c.second;
  }
  return "<missing " + name + ">";
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string current;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      current += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  cells.push_back(current);
  return cells;
}

}  // namespace

TEST(FieldWalker, NamesNestedFieldsAndArrayItems) {
  const FlatRow row = flatten_message(bench::sensor_state(1234));
  EXPECT_EQ(cell(row, "stamp.tick"), "1234");
  EXPECT_EQ(cell(row, "joint_position[3]"), "4.234");
  EXPECT_EQ(std::stod(cell(row, "joint_position[3]")), bench::tick_value(1234, 3)) << "17 digits read back exactly";
  EXPECT_EQ(cell(row, "feet[0].ankle_wrench.force.z"), "302");  // 300 + foot 0 + 1234 % 7
}

TEST(FieldWalker, ColumnCountsOfTheFixedSizeTypes) {
  // Counted by hand from walk_msgs.idl: a field missing from the walker changes these.
  EXPECT_EQ(flatten_message(bench::sensor_state(1)).cells.size(), 2u + 12 + 12 + 2 * (6 + 4 + 4) + 10);
  EXPECT_EQ(flatten_message(bench::ground_truth(1)).cells.size(), 2u + 7 + 3 + 3 + 3 + 12 + 2 + 14 + 12 + 12 + 2);
  EXPECT_EQ(flatten_message(bench::gait_reference(1)).cells.size(), 2u + 4 + 1 + 12 + 14 + 2);
  EXPECT_EQ(flatten_message(bench::correction(1, 0)).cells.size(), 2u + 1 + 10 + 3);
  EXPECT_EQ(flatten_message(bench::joint_command(1)).cells.size(), 2u + 12);
  EXPECT_EQ(flatten_message(bench::request(1)).cells.size(), 6u);
  EXPECT_EQ(flatten_message(bench::reply(1)).cells.size(), 5u);
  EXPECT_EQ(flatten_message(bench::walk_command(1)).cells.size(), 3u);
  EXPECT_EQ(flatten_message(bench::node_status(1, 0)).cells.size(), 9u + 2 * 7);
  EXPECT_EQ(flatten_message(bench::launcher_status(1)).cells.size(), 3u * 5);
  // Two transforms of 2 + 2 names + 3 + 4 numbers; a log line of 2 + 5.
  EXPECT_EQ(flatten_message(bench::frame_transforms(1)).cells.size(), 2u * 11);
  EXPECT_EQ(flatten_message(bench::log_line(1)).cells.size(), 7u);
}

TEST(FieldWalker, EnumsBooleansStrings) {
  const FlatRow status = flatten_message(bench::node_status(9, 2));
  EXPECT_EQ(cell(status, "name"), "bench_node2");
  EXPECT_EQ(cell(status, "state"), "2");  // STATE_ACTIVE
  EXPECT_EQ(cell(status, "parameters[1].name"), "gain1");
  EXPECT_EQ(cell(status, "parameters[1].value"), "0.5");
  EXPECT_EQ(cell(status, "parameters[1].live"), "1");
  const FlatRow launcher = flatten_message(bench::launcher_status(4));
  EXPECT_EQ(cell(launcher, "processes[2].pid"), "1002");
  EXPECT_EQ(cell(launcher, "processes[2].restarts"), "1");
}

TEST(CsvExport, CellQuotingAndFileNames) {
  EXPECT_EQ(csv_cell("plain"), "plain");
  EXPECT_EQ(csv_cell("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_file_name("walk/sensor/state"), "walk.sensor.state.csv");
}

TEST(CsvExport, OneFilePerTopicRowsInLogTimeOrder) {
  const std::string dir = test::temp_dir("csv_export");
  {
    mcap::McapWriter writer;
    ASSERT_TRUE(writer.open(dir + "/in.mcap").is_ok());
    const auto sensor_schema = writer.add_schema("walk::msg::SensorState", "omgidl", "");
    const auto status_schema = writer.add_schema("walk::msg::NodeStatus", "omgidl", "");
    const auto other_schema = writer.add_schema("other::Type", "omgidl", "");
    const auto sensor = writer.add_channel(sensor_schema.value(), "walk/sensor/state", "cdr");
    const auto status = writer.add_channel(status_schema.value(), "walk/node/status", "cdr");
    const auto other = writer.add_channel(other_schema.value(), "other/topic", "cdr");
    for (std::uint64_t tick = 0; tick < 20; ++tick) {
      const auto bytes = test::serialized(bench::sensor_state(tick));
      ASSERT_TRUE(writer.write(sensor.value(), 0, 100 + tick, 50 + tick, bytes.data(), bytes.size()).is_ok());
    }
    auto short_status = bench::node_status(1, 0);
    short_status.parameters().clear();  // no parameters: fewer columns than the next one
    short_status.message("a, \"quoted\" message");
    const auto first = test::serialized(short_status);
    const auto second = test::serialized(bench::node_status(2, 1));
    ASSERT_TRUE(writer.write(status.value(), 0, 200, 200, first.data(), first.size()).is_ok());
    ASSERT_TRUE(writer.write(status.value(), 1, 201, 201, second.data(), second.size()).is_ok());
    const std::uint8_t junk[] = {0, 1, 0, 0, 1};
    ASSERT_TRUE(writer.write(status.value(), 2, 202, 202, junk, sizeof junk).is_ok());
    ASSERT_TRUE(writer.write(other.value(), 0, 203, 203, junk, sizeof junk).is_ok());
    ASSERT_TRUE(writer.close().is_ok());
  }
  mcap::McapReader reader;
  ASSERT_TRUE(reader.open(dir + "/in.mcap").is_ok());
  const auto exported = export_csv(reader, dir + "/csv");
  ASSERT_TRUE(exported.is_ok()) << exported.status().message();
  ASSERT_EQ(exported.value().size(), 3u);

  const auto sensor_lines = lines_of(dir + "/csv/walk.sensor.state.csv");
  ASSERT_EQ(sensor_lines.size(), 21u);
  const auto header = split_csv_line(sensor_lines[0]);
  ASSERT_EQ(header.size(), 2u + 64);
  EXPECT_EQ(header[0], "log_time_ns");
  EXPECT_EQ(header[2], "stamp.tick");
  const auto row5 = split_csv_line(sensor_lines[6]);
  EXPECT_EQ(row5[0], "105");
  EXPECT_EQ(row5[1], "55");
  EXPECT_EQ(row5[2], "5");

  const auto status_lines = lines_of(dir + "/csv/walk.node.status.csv");
  ASSERT_EQ(status_lines.size(), 3u) << "header + 2 rows; the undecodable message is left out";
  const auto status_header = split_csv_line(status_lines[0]);
  ASSERT_EQ(status_header.size(), 2u + 9 + 2 * 7);  // two parameters of 7 fields (name .. description)
  EXPECT_EQ(status_header[10], "parameters[0].name") << "sequence columns keep the IDL's field order";
  EXPECT_EQ(status_header.back(), "message");
  const auto short_row = split_csv_line(status_lines[1]);
  ASSERT_EQ(short_row.size(), status_header.size());
  EXPECT_EQ(short_row[10], "") << "no parameters: empty cells";
  EXPECT_EQ(short_row.back(), "a, \"quoted\" message");
  for (const auto& topic : exported.value()) {
    if (topic.topic == "walk/node/status") EXPECT_EQ(topic.undecodable, 1u);
    if (topic.topic == "other/topic") EXPECT_TRUE(topic.file.empty());
  }
}
