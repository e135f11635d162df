#pragma once
// Which writers of a topic a reader counts as present: matched, and not declared lost by liveliness
// since. DDS's own alive count is not used for this: in Fast DDS 2.9 it now and then stays at 0 for a
// matched writer that has not written yet (seen on the recorder's progress before tick 0: the lockstep
// roll call then waited its full 60 s; docs/timing.md). Likely cause: one liveliness state per remote
// writer for the whole participant, reported to readers only on a change, so an assertion that lands
// before the match turns the writer alive unseen. A matched writer counts from its match; a loss of
// liveliness (a SIGKILLed or SIGSTOPped process) takes it out until it is alive again or unmatched.
// A writer killed before its first liveliness assertion (within about 0.2 s of its creation) has no
// lease to lose: it counts until it unmatches, when its participant's lease ends (20 s).
// Plain: DDS handles come in as bytes.
#include <algorithm>
#include <vector>

#include "walk_runtime/writer_binding.hpp"

namespace walk::runtime {

class WriterPresence {
 public:
  void on_matched(const EndpointKey& writer) { entry(writer).lost = false; }
  void on_unmatched(const EndpointKey& writer) {
    writers_.erase(std::remove_if(writers_.begin(), writers_.end(), [&](const Entry& e) { return e.key == writer; }),
                   writers_.end());
  }
  // Liveliness: alive again (also a first sign of a writer whose match is not reported yet), or lost.
  void on_alive(const EndpointKey& writer) { entry(writer).lost = false; }
  void on_lost(const EndpointKey& writer) {
    for (Entry& e : writers_) {
      if (e.key == writer) e.lost = true;
    }
  }
  int present() const {
    return static_cast<int>(std::count_if(writers_.begin(), writers_.end(), [](const Entry& e) { return !e.lost; }));
  }
  int matched() const { return static_cast<int>(writers_.size()); }

 private:
  struct Entry {
    EndpointKey key;
    bool lost = false;
  };
  Entry& entry(const EndpointKey& writer) {
    for (Entry& e : writers_) {
      if (e.key == writer) return e;
    }
    return writers_.emplace_back(Entry{writer});
  }

  std::vector<Entry> writers_;  // a few per topic; changes only on discovery and liveliness events
};

}  // namespace walk::runtime
