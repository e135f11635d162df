#include "walk_record/file_source.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace walk_record::mcap {

FileSource::~FileSource() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

Status FileSource::open(const std::string& path) {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  path_ = path;
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) {
    return Status::error("cannot open '" + path + "': " + std::strerror(errno));
  }
  struct stat info {};
  if (::fstat(fd_, &info) != 0) {
    return Status::error("cannot stat '" + path + "': " + std::strerror(errno));
  }
  size_ = static_cast<std::uint64_t>(info.st_size);
  return Status::ok();
}

Status FileSource::read(std::uint64_t offset, std::size_t size, std::vector<std::uint8_t>& out) const {
  if (offset > size_ || size > size_ - offset) {
    return Status::error("'" + path_ + "': read of " + std::to_string(size) + " bytes at offset " +
                         std::to_string(offset) + " runs past the end (" + std::to_string(size_) + " bytes)");
  }
  out.resize(size);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t got = ::pread(fd_, out.data() + done, size - done, static_cast<off_t>(offset + done));
    if (got < 0 && errno == EINTR) {
      continue;
    }
    if (got <= 0) {
      const std::string reason = got < 0 ? std::strerror(errno) : "unexpected end of file";
      return Status::error("'" + path_ + "': read at offset " + std::to_string(offset + done) + " failed: " + reason);
    }
    done += static_cast<std::size_t>(got);
  }
  return Status::ok();
}

}  // namespace walk_record::mcap
