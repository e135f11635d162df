#pragma once
// One input of a node, the shape every process's inputs share: a Reader of one topic whose samples wait
// in an Inbox until the node's logic drains them, each arrival waking the node (NodeRuntime::wake: the
// loop thread, or the listener thread itself with WALK_TICK_ON_ARRIVAL=1).
#include <cstddef>
#include <functional>
#include <utility>

#include "walk_runtime/node.hpp"

namespace walk::runtime {

template <class T>
struct InputOptions {
  History history = History::kWithHistory;
  Writers writers = Writers::kAny;
  // Keyed types: the sample to queue when an instance lost all its writers (made from its key).
  std::function<T(const T& key)> when_gone;
};

// For a control-loop stream with one writer (one driver, one planner, one commander, one writer per
// layer): another writer's samples are dropped and counted (docs/topics.md).
template <class T>
InputOptions<T> one_writer() {
  InputOptions<T> options;
  options.writers = Writers::kOnePerInstance;
  return options;
}

template <class T, std::size_t Capacity = 16>
class NodeInput {
 public:
  NodeInput(NodeRuntime& node, const topics::Topic<T>& topic, InputOptions<T> options = {})
      : when_gone_(std::move(options.when_gone)),
        reader_(
            node.dds(), topic, [this, &node](const T& sample) { inbox_.push(sample), node.wake(); },
            when_gone_
                ? typename Reader<T>::OnGone([this, &node](const T& key) { inbox_.push(when_gone_(key)), node.wake(); })
                : typename Reader<T>::OnGone(),
            options.history, options.writers) {}

  // Hands each queued sample to `handle`, oldest first (on the thread running the node's logic).
  template <class F>
  void drain(F&& handle) {
    inbox_.drain(std::forward<F>(handle));
  }
  // Samples refused before the queue (another writer than the bound one) or dropped from a full queue.
  unsigned long dropped() const { return reader_.dropped_samples() + inbox_.dropped(); }
  const Reader<T>& reader() const { return reader_; }

 private:
  Inbox<T, Capacity> inbox_;  // before the reader: there before its first callback, gone after its last
  std::function<T(const T&)> when_gone_;
  Reader<T> reader_;
};

}  // namespace walk::runtime
