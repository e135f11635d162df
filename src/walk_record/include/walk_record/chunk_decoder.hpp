#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "walk_record/byte_reader.hpp"
#include "walk_record/records.hpp"
#include "walk_record/status.hpp"

namespace walk_record::mcap {

/// Decompresses a chunk's records into `records` and checks them against the chunk's
/// uncompressed CRC (skipped when the CRC field is 0, as the spec allows).
Status decompress_and_check(const ChunkView& chunk, std::vector<std::uint8_t>& records);

/// Called for each record of a sequence: its opcode, its content and the offset of its opcode
/// byte from the start of the sequence. Returning an error stops the walk with that error.
using RecordVisitor = std::function<Status(Opcode opcode, ByteReader content, std::size_t offset)>;

/// Walks a complete sequence of records (a chunk's uncompressed records, or a summary section).
/// A record running past the end is an error.
Status for_each_record(const std::uint8_t* data, std::size_t size, const RecordVisitor& visit);

}  // namespace walk_record::mcap
