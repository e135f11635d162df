#include "walk_record/node/csv_export.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <unordered_map>

#include "walk_record/node/raw_type.hpp"

namespace walk_record::node {
namespace {

template <class T>
RowDecoder decoder_of() {
  auto support = std::make_shared<typename walk::msg::TypeSupportOf<T>::type>();
  auto sample = std::make_shared<T>();
  return [support, sample](const std::uint8_t* data, std::size_t size, FlatRow& row) {
    eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
    std::copy(data, data + size, payload.data);
    payload.length = static_cast<uint32_t>(size);
    try {
      if (!support->deserialize(&payload, sample.get())) return false;
    } catch (const std::exception&) {
      return false;
    }
    row.cells.clear();
    flatten(row, "", *sample);
    return true;
  };
}

// Column order of one topic: a field that first shows up late (a sequence item) goes right after
// the field that precedes it in that message, so columns keep the IDL's field order.
struct Columns {
  std::vector<std::string> names;
  std::unordered_map<std::string, std::size_t> index;
  void add(const FlatRow& row) {
    std::size_t next = 0;  // where a new column of this row goes
    for (const auto& cell : row.cells) {
      const auto found = index.find(cell.first);
      if (found != index.end()) {
        next = found->second + 1;
        continue;
      }
      names.insert(names.begin() + static_cast<std::ptrdiff_t>(next), cell.first);
      reindex();
      ++next;
    }
  }
  void reindex() {
    index.clear();
    for (std::size_t i = 0; i < names.size(); ++i) index[names[i]] = i;
  }
};

struct TopicState {
  TopicExport result;
  RowDecoder decode;
  Columns columns;
  std::unique_ptr<std::ofstream> out;
};

}  // namespace

// Every type of the topic table, by its schema (registered) name.
RowDecoder row_decoder_for(const std::string& schema_name) {
#define WALK_DECODER_ROW(id, topic_name, Type, how) \
  if (schema_name == #Type) return decoder_of<Type>();
  WALK_TOPIC_TABLE(WALK_DECODER_ROW)
#undef WALK_DECODER_ROW
  return {};
}

std::string csv_file_name(const std::string& topic) {
  std::string name = topic;
  for (char& c : name) {
    if (c == '/') c = '.';
  }
  return name + ".csv";
}

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

mcap::Result<std::vector<TopicExport>> export_csv(const mcap::McapReader& reader, const std::string& out_dir) {
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) return mcap::Status::error("cannot create " + out_dir + ": " + error.message());
  std::map<std::uint16_t, TopicState> topics;
  for (const auto& [id, channel] : reader.channels()) {
    const mcap::SchemaRecord* schema = reader.schema_of(channel);
    TopicState& state = topics[id];
    state.result.topic = channel.topic;
    if (schema != nullptr) state.decode = row_decoder_for(schema->name);
  }
  FlatRow row;
  // Pass 1: the columns of each topic (sequences make them depend on the data).
  mcap::MessageCursor scan = reader.messages();
  for (mcap::MessageView m; scan.next(m);) {
    TopicState& state = topics[m.channel_id];
    if (state.decode && state.decode(m.data, m.size, row)) state.columns.add(row);
  }
  if (!scan.status()) return scan.status();
  // Pass 2: the rows.
  mcap::MessageCursor cursor = reader.messages();
  std::vector<std::string> cells;
  for (mcap::MessageView m; cursor.next(m);) {
    TopicState& state = topics[m.channel_id];
    if (!state.decode) continue;
    if (!state.decode(m.data, m.size, row)) {
      ++state.result.undecodable;
      continue;
    }
    if (!state.out) {
      state.result.file = (std::filesystem::path(out_dir) / csv_file_name(state.result.topic)).string();
      state.out = std::make_unique<std::ofstream>(state.result.file);
      if (!*state.out) return mcap::Status::error("cannot write " + state.result.file);
      *state.out << "log_time_ns,publish_time_ns";
      for (const auto& name : state.columns.names) *state.out << ',' << csv_cell(name);
      *state.out << '\n';
    }
    cells.assign(state.columns.names.size(), std::string());
    for (auto& cell : row.cells) cells[state.columns.index.at(cell.first)] = std::move(cell.second);
    std::ofstream& out = *state.out;
    out << m.log_time_ns << ',' << m.publish_time_ns;
    for (const auto& cell : cells) out << ',' << csv_cell(cell);
    out << '\n';
    ++state.result.rows;
  }
  if (!cursor.status()) return cursor.status();
  std::vector<TopicExport> results;
  for (auto& [id, state] : topics) {
    if (state.out) {
      state.out->close();
      if (!*state.out) return mcap::Status::error("writing " + state.result.file + " failed");
    }
    results.push_back(state.result);
  }
  return results;
}

}  // namespace walk_record::node
