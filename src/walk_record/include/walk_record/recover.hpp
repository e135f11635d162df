#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "walk_record/status.hpp"

namespace walk_record::mcap {

/// What recover() kept and what it had to leave out.
struct RecoveryReport {
  std::uint64_t chunks_recovered = 0;
  std::uint64_t chunks_dropped = 0;  ///< complete on disk but corrupt (CRC, decompression, framing)
  std::uint64_t messages_recovered = 0;
  std::uint64_t schemas_recovered = 0;
  std::uint64_t channels_recovered = 0;
  std::uint64_t attachments_recovered = 0;
  std::uint64_t records_skipped = 0;  ///< records kept out on purpose (loose messages, metadata)
  std::uint64_t bytes_scanned = 0;    ///< end of the last complete record read
  std::uint64_t bytes_discarded = 0;  ///< partial trailing record (file size - bytes_scanned)
  bool reached_data_end = false;      ///< the input was complete up to its DataEnd record
  std::vector<std::string> problems;  ///< one line per dropped chunk or skipped record
};

/// Rebuilds a valid, indexed MCAP file from one that was cut short (a crashed recording: no
/// summary or footer, maybe a partial record at the end). Reads the input record by record from
/// the start and keeps every complete Schema, Channel and Chunk record whose contents check out
/// (chunk decompressed and its CRC matched; the chunk's compressed bytes are copied as they are),
/// writes fresh Message Index records after each chunk, then a new summary and footer.
/// Fails only when the input is not MCAP (bad magic or no complete Header), or on I/O errors.
/// `out_path` must differ from `broken_path`.
Result<RecoveryReport> recover(const std::string& broken_path, const std::string& out_path);

}  // namespace walk_record::mcap
