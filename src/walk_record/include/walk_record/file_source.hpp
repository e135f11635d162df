#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "walk_record/status.hpp"

namespace walk_record::mcap {

/// A read-only file read at explicit offsets (pread), so readers can seek to the footer, the
/// summary and single chunks without loading the whole recording.
class FileSource {
 public:
  FileSource() = default;
  ~FileSource();
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;

  Status open(const std::string& path);
  /// Reads exactly `size` bytes at `offset` into `out` (resized); a short read is an error.
  Status read(std::uint64_t offset, std::size_t size, std::vector<std::uint8_t>& out) const;

  std::uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }

 private:
  int fd_ = -1;
  std::uint64_t size_ = 0;
  std::string path_;
};

}  // namespace walk_record::mcap
