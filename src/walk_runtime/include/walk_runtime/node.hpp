#pragma once
// What every process of the stack is: a named node with a lifecycle, live parameters, a status
// heartbeat and a request handler, running its logic on one EventLoop thread.
//
// Lifecycle (after ros2_control): UNCONFIGURED -> configure() -> INACTIVE <-> ACTIVE; a fault -> ERROR.
// `walkctl enable/disable NAME` moves between INACTIVE and ACTIVE. What "inactive" means is the node's
// own: a controller keeps publishing with its error forced to zero, so its output decays smoothly.
//
// --check-config (walk_launch --check): the node makes no participant. Every node reads and checks its
// whole configuration before it creates its first reader or writer, so the first call of dds(),
// configured() or spin() means the configuration passed: the process prints "[NAME] configuration OK"
// and exits 0 there. A refused configuration throws before that, and exits 2 as in a normal start.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "walk_config/config_reader.hpp"
#include "walk_interfaces/topics.hpp"
#include "walk_runtime/dds_io.hpp"
#include "walk_runtime/event_loop.hpp"
#include "walk_runtime/inbox.hpp"
#include "walk_runtime/logic_runner.hpp"
#include "walk_runtime/node_args.hpp"
#include "walk_runtime/parameters.hpp"
#include "walk_runtime/request_log.hpp"

namespace walk::runtime {

using walk::msg::NodeState;

// The read-only parameter every node reports its dropped inputs in (a counter, not a config key).
inline constexpr const char* kDroppedInputsParameter = "dropped_inputs";
/// The bound of NodeStatus.parameters (walk_msgs.idl); the ZMP layer, with its step adjuster and foothold
/// keeper, declares 25.
inline constexpr std::size_t kMaxStatusParameters = 40;

class NodeRuntime {
 public:
  explicit NodeRuntime(NodeOptions options);
  ~NodeRuntime();  // publishes FINALIZED (a failed node first waits up to 2 s for a status reader), then
                   // the participant removes its shared memory
  NodeRuntime(const NodeRuntime&) = delete;
  NodeRuntime& operator=(const NodeRuntime&) = delete;

  const std::string& name() const { return options_.name; }
  Participant& dds();  // under --check-config: exits 0 (see above)
  EventLoop& loop() { return loop_; }
  // A listener queued an input: the logic runs next, on the loop thread or at once on this one
  // (logic_runner.hpp, WALK_TICK_ON_ARRIVAL).
  void wake() { logic_.input_arrived(); }
  ParameterTable& parameters() { return parameters_; }

  // The node's config file with its --set overrides, or an empty mapping named after the node.
  config::ConfigReader load_config() const;

  // Lifecycle. Hooks run on the loop thread; a hook that throws puts the node in ERROR with its message.
  void on_activate(std::function<void()> hook) { on_activate_ = std::move(hook); }
  void on_deactivate(std::function<void()> hook) { on_deactivate_ = std::move(hook); }
  // Extra requests a particular node answers (the launcher's start/stop): return true when handled,
  // filling `ok` and `message` for the reply.
  using RequestHandler = std::function<bool(const walk::msg::Request&, bool& ok, std::string& message)>;
  void on_request(RequestHandler handler) { on_request_ = std::move(handler); }

  // Marks configuration done: INACTIVE, then ACTIVE unless started with --inactive.
  void configured();
  bool active() const { return state_ == NodeState::STATE_ACTIVE; }
  NodeState state() const { return state_; }
  void fail(const std::string& message);

  // Telemetry shown by `walkctl list` and recorded with every run.
  void record_tick(std::uint64_t tick);
  void count_rejected_input() { ++rejected_inputs_; }
  // Inputs refused for who sent them or when, not for their values: a second writer, a flood, a tick
  // that is not the current one. Shown as the read-only parameter dropped_inputs (walkctl list: DROPPED).
  void count_dropped_input() { ++dropped_inputs_; }
  // Adds a counter kept elsewhere (a Reader's dropped_samples()) to dropped_inputs.
  void add_dropped_inputs(std::function<unsigned long()> counter) { drop_counters_.push_back(std::move(counter)); }
  unsigned long dropped_inputs() const;
  void count_missed_deadline() { ++missed_deadlines_; }
  void count_fault(unsigned long n = 1) { faults_ += n; }
  void set_message(const std::string& message) { message_ = message; }

  // Runs until SIGINT/SIGTERM or request_stop(): on every wake (data, request, or `idle_period_s`
  // without either) it handles requests, calls `on_wake`, and sends the heartbeat when due; with
  // WALK_TICK_ON_ARRIVAL=1 an input's listener thread calls `on_wake` too (never two threads at once).
  // `next_wait_s`, when given, is asked after every pass how long the loop may sleep before the next
  // (a real-time driver's next tick, so that it wakes on time rather than polling); at most
  // `idle_period_s`. Returns the process exit code (0 on a signal-requested stop).
  int spin(const std::function<void()>& on_wake, double idle_period_s = 0.1,
           const std::function<double()>& next_wait_s = {});

 private:
  void handle_request(const walk::msg::Request& request);
  void reply(const walk::msg::Request& request, bool ok, const std::string& message);
  void send_reply(const walk::msg::Request& request, bool ok, const std::string& message);
  void transition(NodeState next);
  void publish_status();
  void heartbeat_when_due();
  std::string describe_parameters() const;
  [[noreturn]] void end_config_check() const;

  NodeOptions options_;
  EventLoop loop_;  // first: blocks signals before DDS starts its threads
  LogicRunner logic_;
  std::unique_ptr<Participant> participant_;
  ParameterTable parameters_;
  std::unique_ptr<Writer<walk::msg::NodeStatus>> status_writer_;
  std::unique_ptr<Writer<walk::msg::Reply>> reply_writer_;
  Inbox<walk::msg::Request> requests_;
  RequestLog answered_;
  std::unique_ptr<Reader<walk::msg::Request>> request_reader_;
  std::function<void()> on_activate_;
  std::function<void()> on_deactivate_;
  RequestHandler on_request_;

  NodeState state_ = NodeState::STATE_UNCONFIGURED;
  std::string message_;
  std::uint64_t last_tick_ = 0;
  std::uint64_t ticks_in_window_ = 0;
  double rate_hz_ = 0.0;
  unsigned long rejected_inputs_ = 0;
  unsigned long missed_deadlines_ = 0;
  unsigned long faults_ = 0;
  unsigned long dropped_inputs_ = 0;
  unsigned long dropped_reported_ = 0;  // dropped_inputs() at the last status
  std::vector<std::function<unsigned long()>> drop_counters_;
  std::chrono::steady_clock::time_point window_start_;
  std::chrono::steady_clock::time_point next_heartbeat_;
};

}  // namespace walk::runtime
