// Fuzz target: bytes as an MCAP file -> what walk_export and walk_play do with it (McapReader::open,
// the summary's schemas and channels, verify(), every message through the log-time cursor and per
// chunk, export_csv's decoding of each payload by its schema), and what the recorder does with a
// crashed recording (recover(), whose output must then open and verify).
// Allowed outcome for bad input: an error Status naming the file. A crash, a hang or an allocation
// beyond -rss_limit_mb / -malloc_limit_mb is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_files.hpp"
#include "walk_record/mcap_reader.hpp"
#include "walk_record/node/csv_export.hpp"
#include "walk_record/recover.hpp"

namespace mcap = walk_record::mcap;

namespace {

// An error must say which file it is about.
void check_names(const mcap::Status& status, const std::string& path) {
  if (!status && status.message().find(path) == std::string::npos) {
    std::fprintf(stderr, "error without the file name: %s\n", status.message().c_str());
    std::abort();
  }
}

void read(const mcap::McapReader& reader) {
  for (const auto& [id, channel] : reader.channels()) {
    const mcap::SchemaRecord* schema = reader.schema_of(channel);
    (void)id;
    (void)schema;
  }
  (void)reader.verify();
  std::size_t messages = 0;
  mcap::MessageCursor cursor = reader.messages();
  for (mcap::MessageView m; cursor.next(m);) {
    if (m.size > 0 && m.data == nullptr) std::abort();
    ++messages;
  }
  for (std::size_t i = 0; i < reader.chunk_indexes().size(); ++i) {
    (void)reader.for_each_message_in_chunk(i, [](const mcap::MessageView&) {});
  }
  (void)walk_record::node::export_csv(reader, walk_fuzz::scratch_dir() + "/csv");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = walk_fuzz::write_scratch("input.mcap", data, size);
  mcap::McapReader reader;
  const mcap::Status opened = reader.open(path);
  check_names(opened, path);
  if (opened) read(reader);

  const std::string recovered = walk_fuzz::scratch_dir() + "/recovered.mcap";
  std::remove(recovered.c_str());
  const auto report = mcap::recover(path, recovered);
  if (report) {
    mcap::McapReader again;
    const mcap::Status status = again.open(recovered);
    const mcap::Status verified = status ? again.verify() : status;
    if (!verified) {
      std::fprintf(stderr, "recover() wrote a file that does not verify: %s\n", verified.message().c_str());
      std::abort();
    }
    read(again);
  }
  return 0;
}
