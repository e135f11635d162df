#include "walk_runtime/node.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace walk::runtime {
namespace {

constexpr double kHeartbeatPeriod_s = 0.5;

const char* state_text(NodeState state) {
  switch (state) {
    case NodeState::STATE_UNCONFIGURED: return "unconfigured";
    case NodeState::STATE_INACTIVE: return "inactive";
    case NodeState::STATE_ACTIVE: return "active";
    case NodeState::STATE_ERROR: return "error";
    case NodeState::STATE_FINALIZED: return "finalized";
  }
  return "?";
}

// The environment's choice of logic thread; a value it does not know ends the process (exit 2), as a
// bad WALK_RT_PRIORITY does: a run asked for one is never quietly measured with the other.
LogicThread logic_thread_or_exit(const std::string& node) {
  try {
    return logic_thread_from_env();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "[%s] %s\n", node.c_str(), e.what());
    std::exit(2);
  }
}

}  // namespace

NodeRuntime::NodeRuntime(NodeOptions options)
    : options_(std::move(options)), logic_(loop_, logic_thread_or_exit(options_.name)) {
  // Under walk_launch stdout is a pipe, which stdio buffers fully: lines would arrive late, out of order
  // with stderr, or not at all when the process is killed.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  if (options_.check_config) return;
  if (logic_.thread() == LogicThread::kArrival)
    std::fprintf(stderr, "[%s] logic on the listener threads (WALK_TICK_ON_ARRIVAL=1)\n",
                 options_.name.c_str());  // no DDS: the configuration is checked, then the process exits
  participant_ = std::make_unique<Participant>(options_.name, domain_id_from_env(), ParticipantKind::kNode);
  status_writer_ = std::make_unique<Writer<walk::msg::NodeStatus>>(*participant_, topics::kNodeStatus);
  reply_writer_ = std::make_unique<Writer<walk::msg::Reply>>(*participant_, topics::kReply);
  request_reader_ = std::make_unique<Reader<walk::msg::Request>>(*participant_, topics::kRequest,
                                                                 [this](const walk::msg::Request& request) {
                                                                   if (request.target() == options_.name) {
                                                                     requests_.push(request);
                                                                     loop_.notify();
                                                                   }
                                                                 });
  window_start_ = next_heartbeat_ = std::chrono::steady_clock::now();
  publish_status();
}

NodeRuntime::~NodeRuntime() {
  if (!participant_) return;
  // A node that ends in ERROR (a refused configuration exits within milliseconds, before discovery)
  // waits up to 2 s for a status reader, so that the launcher and walkctl learn why it stopped.
  const bool failed = state_ == NodeState::STATE_ERROR;
  if (failed) status_writer_->wait_for_readers(1, 2.0);
  state_ = NodeState::STATE_FINALIZED;
  publish_status();
  status_writer_->wait_for_acks(failed ? 1.0 : 0.2);
  request_reader_.reset();
  reply_writer_.reset();
  status_writer_.reset();
  participant_.reset();
}

Participant& NodeRuntime::dds() {
  if (!participant_) end_config_check();
  return *participant_;
}

void NodeRuntime::end_config_check() const {
  const std::string source = options_.config_path.empty() ? "no --config" : options_.config_path;
  std::printf("[%s] configuration OK (%s, %zu --set)\n", options_.name.c_str(), source.c_str(),
              options_.overrides.size());
  std::exit(0);  // nothing long-running has started: the stack needs no unwinding
}

config::ConfigReader NodeRuntime::load_config() const {
  if (options_.config_path.empty()) {
    YAML::Node root(YAML::NodeType::Map);
    config::apply_overrides(root, options_.overrides, "--set");
    return config::ConfigReader(root, options_.name + " (no --config)");
  }
  return config::ConfigReader::load(options_.config_path, options_.overrides);
}

void NodeRuntime::configured() {
  if (options_.check_config) end_config_check();
  parameters_.declare(
      {kDroppedInputsParameter, "", 0.0, 1e18, false, "inputs refused for their writer or tick (read-only)"},
      [this] { return static_cast<double>(dropped_reported_); },
      [](double) { return std::string("read-only: counted by the node"); });
  transition(NodeState::STATE_INACTIVE);
  if (options_.start_active) transition(NodeState::STATE_ACTIVE);
}

void NodeRuntime::fail(const std::string& message) {
  ++faults_;
  message_ = message;
  std::fprintf(stderr, "[%s] error: %s\n", options_.name.c_str(), message.c_str());
  state_ = NodeState::STATE_ERROR;
  publish_status();
}

void NodeRuntime::transition(NodeState next) {
  if (next == state_) return;
  try {
    if (next == NodeState::STATE_ACTIVE && on_activate_) on_activate_();
    if (state_ == NodeState::STATE_ACTIVE && next == NodeState::STATE_INACTIVE && on_deactivate_) on_deactivate_();
  } catch (const std::exception& e) {
    fail(std::string("transition to ") + state_text(next) + " failed: " + e.what());
    return;
  }
  state_ = next;
  publish_status();
}

unsigned long NodeRuntime::dropped_inputs() const {
  unsigned long total = dropped_inputs_;
  for (const auto& counter : drop_counters_) total += counter();
  return total;
}

void NodeRuntime::record_tick(std::uint64_t tick) {
  last_tick_ = tick;
  ++ticks_in_window_;
}

void NodeRuntime::publish_status() {
  if (!status_writer_) return;  // --check-config: not on the DDS graph
  // The counters live in the node's readers, which are gone when the destructor sends the last status.
  if (state_ != NodeState::STATE_FINALIZED) dropped_reported_ = dropped_inputs();
  walk::msg::NodeStatus status;
  status.name(options_.name);
  status.state(state_);
  status.role(options_.role);
  status.last_tick(last_tick_);
  status.rate_hz(rate_hz_);
  status.rejected_inputs(rejected_inputs_);
  status.missed_deadlines(missed_deadlines_);
  status.faults(faults_);
  status.message(message_.substr(0, 95));
  for (const auto& entry : parameters_.entries()) {
    if (status.parameters().size() >= kMaxStatusParameters) break;
    walk::msg::ParameterValue value;
    value.name(entry.spec.name.substr(0, 31));
    value.value(entry.get());
    value.min(entry.spec.min);
    value.max(entry.spec.max);
    value.live(entry.spec.live);
    value.unit(entry.spec.unit.substr(0, 15));
    value.description(entry.spec.description.substr(0, 95));
    status.parameters().push_back(value);
  }
  status_writer_->write(status);
}

std::string NodeRuntime::describe_parameters() const {
  std::ostringstream out;
  for (const auto& entry : parameters_.entries()) {
    out << entry.spec.name << "=" << entry.get() << " ";
  }
  return out.str();
}

void NodeRuntime::reply(const walk::msg::Request& request, bool ok, const std::string& message) {
  answered_.remember(request.client().to_string(), request.id(), ok, message);
  send_reply(request, ok, message);
}

void NodeRuntime::send_reply(const walk::msg::Request& request, bool ok, const std::string& message) {
  walk::msg::Reply answer;
  answer.id(request.id());
  answer.client(request.client());
  answer.target(options_.name);
  answer.ok(ok);
  answer.message(message.substr(0, 127));
  reply_writer_->write(answer);
}

void NodeRuntime::handle_request(const walk::msg::Request& request) {
  using walk::msg::RequestKind;
  if (const auto* seen = answered_.find(request.client().to_string(), request.id())) {
    send_reply(request, seen->ok, seen->message);  // a re-sent copy: answer again, do not act twice
    return;
  }
  bool ok = false;
  std::string message;
  if (on_request_ && on_request_(request, ok, message)) {
    reply(request, ok, message);
    return;
  }
  switch (request.kind()) {
    case RequestKind::REQUEST_ENABLE:
    case RequestKind::REQUEST_DISABLE: {
      if (state_ == NodeState::STATE_UNCONFIGURED || state_ == NodeState::STATE_ERROR) {
        reply(request, false, std::string("cannot switch a node that is ") + state_text(state_));
        return;
      }
      const bool enable = request.kind() == RequestKind::REQUEST_ENABLE;
      transition(enable ? NodeState::STATE_ACTIVE : NodeState::STATE_INACTIVE);
      reply(request, state_ == (enable ? NodeState::STATE_ACTIVE : NodeState::STATE_INACTIVE),
            std::string("state ") + state_text(state_));
      return;
    }
    case RequestKind::REQUEST_SET_PARAMETER: {
      const std::string error = parameters_.set(request.parameter().to_string(), request.value(), active());
      if (error.empty()) publish_status();
      reply(request, error.empty(), error.empty() ? "set " + request.parameter().to_string() : error);
      return;
    }
    case RequestKind::REQUEST_GET:
      publish_status();
      reply(request, true, std::string("state ") + state_text(state_) + "; " + describe_parameters());
      return;
    default: reply(request, false, "this request is for the launcher, not a node");
  }
}

int NodeRuntime::spin(const std::function<void()>& on_wake, double idle_period_s,
                      const std::function<double()>& next_wait_s) {
  if (options_.check_config) end_config_check();
  logic_.set_logic(on_wake);
  double wait_s = idle_period_s;
  // Made once: a lambda of five references converted at every pass would allocate at every pass.
  const std::function<void()> pass = [&] {
    requests_.drain([this](const walk::msg::Request& request) { handle_request(request); });
    on_wake();
    heartbeat_when_due();
    wait_s = next_wait_s ? std::clamp(next_wait_s(), 0.0, idle_period_s) : idle_period_s;
  };
  try {
    while (loop_.wait(wait_s)) logic_.run_pass(pass);
  } catch (...) {
    logic_.set_logic({});
    throw;
  }
  logic_.set_logic({});
  return 0;
}

void NodeRuntime::heartbeat_when_due() {
  const auto now = std::chrono::steady_clock::now();
  if (now < next_heartbeat_) return;
  const double window_s = std::chrono::duration<double>(now - window_start_).count();
  rate_hz_ = window_s > 0.0 ? static_cast<double>(ticks_in_window_) / window_s : 0.0;
  ticks_in_window_ = 0;
  window_start_ = now;
  next_heartbeat_ = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(kHeartbeatPeriod_s));
  publish_status();
}

}  // namespace walk::runtime
