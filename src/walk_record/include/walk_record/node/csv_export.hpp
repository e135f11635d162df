#pragma once
// walk_export: one CSV file per topic of a recording, one row per message in log-time order.
// Columns: log_time_ns, publish_time_ns, then every field flattened (walk_fields/field_walker.hpp).
// The payload is decoded with the generated C++ type named by the channel's schema, so the CSV shows
// what the stack's own processes would read. A sequence field gets as many columns as its longest
// instance in the file; shorter rows leave the extra cells empty.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "walk_fields/field_walker.hpp"
#include "walk_record/mcap_reader.hpp"

namespace walk_record::node {

using walk::fields::FlatRow;

// Decodes one payload into its flattened fields; false when the bytes do not decode as that type.
using RowDecoder = std::function<bool(const std::uint8_t* data, std::size_t size, FlatRow& row)>;
// The decoder for a schema name (walk::msg::SensorState, ...); empty for a type the stack has not.
RowDecoder row_decoder_for(const std::string& schema_name);

// "walk/sensor/state" -> "walk.sensor.state.csv".
std::string csv_file_name(const std::string& topic);
// Quotes a cell holding a comma, quote or line break (RFC 4180).
std::string csv_cell(const std::string& text);

struct TopicExport {
  std::string topic;
  std::string file;  // empty: topic not exported (unknown type)
  std::uint64_t rows = 0;
  std::uint64_t undecodable = 0;  // messages left out because they did not decode
};

// Writes OUT_DIR/<topic>.csv for every channel of `reader` with messages. Creates OUT_DIR.
mcap::Result<std::vector<TopicExport>> export_csv(const mcap::McapReader& reader, const std::string& out_dir);

}  // namespace walk_record::node
