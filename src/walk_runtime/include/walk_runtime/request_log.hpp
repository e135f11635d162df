#pragma once
// At-most-once requests. A tool re-sends a request until it sees the reply (the reply may be lost to a
// discovery race: the node answered before it matched the tool's reply reader). Executing the re-sent
// copy again would turn `walkctl stop X` into "X is not running" and `walkctl enable` into a second
// transition. The node remembers the reply to each of the last requests by (client, id) and answers a
// duplicate with the remembered reply instead of acting again.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace walk::runtime {

class RequestLog {
 public:
  struct Entry {
    std::string client;
    std::uint64_t id = 0;
    bool ok = false;
    std::string message;
  };

  // The remembered reply to (client, id), or nullptr if that request was not seen yet.
  const Entry* find(const std::string& client, std::uint64_t id) const {
    for (std::size_t i = 0; i < count_; ++i) {
      if (entries_[i].id == id && entries_[i].client == client) return &entries_[i];
    }
    return nullptr;
  }

  // Remembers a reply; the oldest entry is forgotten once kCapacity are held.
  void remember(const std::string& client, std::uint64_t id, bool ok, const std::string& message) {
    entries_[next_] = Entry{client, id, ok, message};
    next_ = (next_ + 1) % kCapacity;
    if (count_ < kCapacity) ++count_;
  }

  static constexpr std::size_t kCapacity = 32;

 private:
  std::array<Entry, kCapacity> entries_{};
  std::size_t next_ = 0;
  std::size_t count_ = 0;
};

}  // namespace walk::runtime
