#include "walk_record/chunk_decoder.hpp"

#include "walk_record/compression.hpp"
#include "walk_record/crc32.hpp"

namespace walk_record::mcap {

Status decompress_and_check(const ChunkView& chunk, std::vector<std::uint8_t>& records) {
  Status decompressed =
      decompress_chunk(chunk.compression, chunk.records, chunk.records_size, chunk.uncompressed_size, records);
  if (!decompressed) {
    return decompressed;
  }
  if (chunk.uncompressed_crc != 0) {
    const std::uint32_t actual = crc32(records.data(), records.size());
    if (actual != chunk.uncompressed_crc) {
      return Status::error("chunk CRC mismatch: records hash to " + std::to_string(actual) + ", chunk says " +
                           std::to_string(chunk.uncompressed_crc));
    }
  }
  return Status::ok();
}

Status for_each_record(const std::uint8_t* data, std::size_t size, const RecordVisitor& visit) {
  ByteReader in(data, size);
  while (in.remaining() > 0) {
    const std::size_t offset = in.position();
    const auto opcode = static_cast<Opcode>(in.u8());
    const std::uint64_t length = in.u64();
    if (!in.ok() || length > in.remaining()) {
      return Status::error("record at offset " + std::to_string(offset) + " (opcode " +
                           std::to_string(static_cast<int>(opcode)) + ") runs past the end");
    }
    Status visited = visit(opcode, in.sub_reader(static_cast<std::size_t>(length)), offset);
    if (!visited) {
      return visited;
    }
  }
  return Status::ok();
}

}  // namespace walk_record::mcap
