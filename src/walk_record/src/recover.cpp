#include "walk_record/recover.hpp"

#include <algorithm>
#include <cstring>
#include <map>

#include "walk_record/chunk_decoder.hpp"
#include "walk_record/file_source.hpp"
#include "walk_record/mcap_assembler.hpp"
#include "walk_record/record_codec.hpp"

namespace walk_record::mcap {
namespace {

/// A chunk that passed every check, with what the output needs to re-index it.
struct CheckedChunk {
  ChunkView view;
  std::vector<SchemaRecord> schemas;    // records inside the chunk
  std::vector<ChannelRecord> channels;  // records inside the chunk
  std::map<std::uint16_t, std::vector<MessageIndexEntry>> index;
};

class Recovery {
 public:
  Recovery(const FileSource& input, McapAssembler& output, RecoveryReport& report)
      : input_(input), output_(output), report_(report) {}

  /// Walks the data section from `offset` until DataEnd or the first incomplete record.
  Status scan(std::uint64_t offset) {
    std::vector<std::uint8_t> prefix;
    while (offset + kRecordPrefixBytes <= input_.size()) {
      Status status = input_.read(offset, kRecordPrefixBytes, prefix);
      if (!status) return status;
      ByteReader in(prefix.data(), prefix.size());
      const auto opcode = static_cast<Opcode>(in.u8());
      const std::uint64_t length = in.u64();
      const std::uint64_t content_start = offset + kRecordPrefixBytes;
      if (length > input_.size() - content_start) break;  // partial trailing record
      if (opcode == Opcode::kDataEnd) {
        report_.reached_data_end = true;
        offset = content_start + length;
        break;
      }
      status = input_.read(content_start, static_cast<std::size_t>(length), content_);
      if (!status) return status;
      status = keep(opcode, offset);
      if (!status) return status;
      offset = content_start + length;
    }
    report_.bytes_scanned = offset;
    report_.bytes_discarded = input_.size() - offset;
    return Status::ok();
  }

 private:
  Status keep(Opcode opcode, std::uint64_t offset) {
    const ByteReader content(content_.data(), content_.size());
    switch (opcode) {
      case Opcode::kSchema: {
        SchemaRecord schema;
        if (!decode_schema(content, schema)) return skip("malformed Schema", offset);
        return keep_schema(schema, offset);
      }
      case Opcode::kChannel: {
        ChannelRecord channel;
        if (!decode_channel(content, channel)) return skip("malformed Channel", offset);
        return keep_channel(channel, offset);
      }
      case Opcode::kChunk: return keep_chunk(content, offset);
      case Opcode::kMessageIndex: return Status::ok();  // rebuilt from the chunk itself
      case Opcode::kAttachment: return keep_attachment(content, offset);
      default:
        return skip("record with opcode " + std::to_string(static_cast<int>(opcode)) + " is not carried over", offset);
    }
  }

  Status keep_schema(const SchemaRecord& schema, std::uint64_t offset) {
    const bool known = output_.has_schema(schema.id);
    return count_kept(output_.add_schema(schema), known, offset, report_.schemas_recovered);
  }

  Status keep_channel(const ChannelRecord& channel, std::uint64_t offset) {
    const bool known = output_.has_channel(channel.id);
    return count_kept(output_.add_channel(channel), known, offset, report_.channels_recovered);
  }

  // A schema or channel the output took (`added`) counts in `recovered` unless it held it already (`known`).
  Status count_kept(const Status& added, bool known, std::uint64_t offset, std::uint64_t& recovered) {
    if (!added) return skip(added.message(), offset);
    recovered += known ? 0 : 1;
    return Status::ok();
  }

  // The recorder attaches the robot description (URDF): a recovered file must still draw the robot.
  Status keep_attachment(ByteReader content, std::uint64_t offset) {
    AttachmentRecord attachment;
    if (!decode_attachment(content, attachment)) return skip("malformed Attachment (or its crc)", offset);
    Status added = output_.add_attachment(attachment);
    if (!added) return skip(added.message(), offset);
    ++report_.attachments_recovered;
    return Status::ok();
  }

  Status keep_chunk(ByteReader content, std::uint64_t offset) {
    CheckedChunk chunk;
    Status checked = check_chunk(content, chunk);
    if (!checked) {
      ++report_.chunks_dropped;
      report_.problems.push_back("chunk at offset " + std::to_string(offset) + " dropped: " + checked.message());
      return Status::ok();
    }
    for (const SchemaRecord& schema : chunk.schemas) keep_schema(schema, offset);
    for (const ChannelRecord& channel : chunk.channels) keep_channel(channel, offset);
    std::vector<ChannelIndexRef> refs;
    std::uint64_t messages = 0;
    for (auto& [channel_id, entries] : chunk.index) {
      std::stable_sort(entries.begin(), entries.end(), [](const MessageIndexEntry& a, const MessageIndexEntry& b) {
        return a.log_time_ns < b.log_time_ns;
      });
      refs.push_back({channel_id, &entries});
      messages += entries.size();
    }
    Status written = output_.add_chunk(chunk.view, refs);
    if (!written) return written;
    ++report_.chunks_recovered;
    report_.messages_recovered += messages;
    return Status::ok();
  }

  /// Decompresses and CRC-checks the chunk and indexes its messages; every message must refer to
  /// a channel defined before it (in the file or earlier in the chunk).
  Status check_chunk(ByteReader content, CheckedChunk& chunk) {
    if (!decode_chunk(content, chunk.view)) return Status::error("malformed Chunk header");
    Status status = decompress_and_check(chunk.view, records_);
    if (!status) return status;
    std::map<std::uint16_t, bool> chunk_channels;
    return for_each_record(
        records_.data(), records_.size(), [&](Opcode opcode, ByteReader record, std::size_t at) -> Status {
          const std::string where = " at records offset " + std::to_string(at);
          if (opcode == Opcode::kSchema) {
            chunk.schemas.emplace_back();
            return decode_schema(record, chunk.schemas.back()) ? Status::ok() : Status::error("bad Schema" + where);
          }
          if (opcode == Opcode::kChannel) {
            chunk.channels.emplace_back();
            if (!decode_channel(record, chunk.channels.back())) {
              return Status::error("bad Channel" + where);
            }
            chunk_channels[chunk.channels.back().id] = true;
            return Status::ok();
          }
          if (opcode != Opcode::kMessage) return Status::ok();
          MessageView message;
          if (!decode_message(record, message)) return Status::error("bad Message" + where);
          if (!output_.has_channel(message.channel_id) && chunk_channels.count(message.channel_id) == 0) {
            return Status::error("Message" + where + " on undefined channel " + std::to_string(message.channel_id));
          }
          chunk.index[message.channel_id].push_back({message.log_time_ns, at});
          return Status::ok();
        });
  }

  Status skip(const std::string& why, std::uint64_t offset) {
    ++report_.records_skipped;
    report_.problems.push_back("record at offset " + std::to_string(offset) + " skipped: " + why);
    return Status::ok();
  }

  const FileSource& input_;
  McapAssembler& output_;
  RecoveryReport& report_;
  std::vector<std::uint8_t> content_;
  std::vector<std::uint8_t> records_;
};

/// Checks the magic and reads the Header; returns the offset just after it.
Result<std::uint64_t> read_preamble(const FileSource& input, HeaderRecord& header) {
  std::vector<std::uint8_t> bytes;
  const std::uint64_t prefix_end = kMagic.size() + kRecordPrefixBytes;
  if (input.size() < prefix_end || !input.read(0, prefix_end, bytes) ||
      std::memcmp(bytes.data(), kMagic.data(), kMagic.size()) != 0) {
    return Status::error("'" + input.path() + "' does not start with the MCAP magic and a Header");
  }
  ByteReader prefix(bytes.data() + kMagic.size(), kRecordPrefixBytes);
  const auto opcode = static_cast<Opcode>(prefix.u8());
  const std::uint64_t length = prefix.u64();
  if (opcode != Opcode::kHeader || length > input.size() - prefix_end) {
    return Status::error("'" + input.path() + "' has no complete Header record");
  }
  if (!input.read(prefix_end, static_cast<std::size_t>(length), bytes) ||
      !decode_header(ByteReader(bytes.data(), bytes.size()), header)) {
    return Status::error("'" + input.path() + "' has a malformed Header record");
  }
  return prefix_end + length;
}

}  // namespace

Result<RecoveryReport> recover(const std::string& broken_path, const std::string& out_path) {
  if (broken_path == out_path) {
    return Status::error("recover: output path must differ from the input '" + broken_path + "'");
  }
  FileSource input;
  Status status = input.open(broken_path);
  if (!status) return Status::error("recover: " + status.message());
  HeaderRecord header;
  Result<std::uint64_t> data_start = read_preamble(input, header);
  if (!data_start) return Status::error("recover: " + data_start.status().message());

  McapAssembler output;
  status = output.open(out_path, header);
  if (!status) return Status::error("recover: " + status.message());
  RecoveryReport report;
  Recovery recovery(input, output, report);
  status = recovery.scan(data_start.value());
  if (status) status = output.finish();
  if (!status) return Status::error("recover('" + broken_path + "'): " + status.message());
  return report;
}

}  // namespace walk_record::mcap
