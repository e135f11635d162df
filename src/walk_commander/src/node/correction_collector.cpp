#include "correction_collector.hpp"

#include "commander_messages.hpp"
#include "walk_runtime/input_checks.hpp"

namespace walk_commander {

CorrectionCollector::CorrectionCollector(const walk_control::MixerConfig& config) : mixer_(config) {}

CorrectionCollector::Source* CorrectionCollector::find(const std::string& name) {
  for (std::size_t i = 0; i < count_; ++i) {
    if (sources_[i].name == name) return &sources_[i];
  }
  return nullptr;
}

CorrectionCollector::Source* CorrectionCollector::add(const std::string& name) {
  if (count_ == sources_.size()) return nullptr;
  Source* source = &sources_[count_++];
  source->name = name;
  source->id = mixer_.add_source(name);
  return source;
}

void CorrectionCollector::expect(const std::string& name) {
  Source* source = find(name);
  if (source == nullptr) {
    add(name);
  } else {
    source->gone = false;
  }
}

bool CorrectionCollector::is_controller(const std::string& name) const {
  for (const auto& known : controllers_) {
    if (known == name) return true;
  }
  return false;
}

Receipt CorrectionCollector::on_correction(const walk::msg::Correction& correction) {
  const Receipt receipt = take(correction);
  rejected_ += receipt == Receipt::kRejected;
  dropped_ += receipt == Receipt::kDropped;
  return receipt;
}

// The first correction of a tick answers it, whatever its values; a refused one answers with nothing,
// so the tick is not waited for and the source decays as if it had missed it.
Receipt CorrectionCollector::take(const walk::msg::Correction& correction) {
  const std::string name = correction.source().to_string();
  if (!is_controller(name)) return Receipt::kDropped;
  Source* source = find(name);
  if (source == nullptr) source = add(name);
  if (source == nullptr) return Receipt::kRejected;  // more controllers than the mixer has slots for
  const std::uint64_t tick = correction.stamp().tick();
  if (source->answered && tick <= source->answered_tick) {
    return source->has_latest && correction == source->latest ? Receipt::kResent : Receipt::kDropped;
  }
  source->answered = true;
  source->answered_tick = tick;
  source->gone = false;
  if (!walk::runtime::check_correction(correction).empty()) return Receipt::kRejected;
  source->latest = correction;
  source->has_latest = true;
  return Receipt::kTaken;
}

void CorrectionCollector::on_status(const walk::msg::NodeStatus& status) {
  const auto state = status.state();
  const bool running = state == walk::msg::NodeState::STATE_ACTIVE || state == walk::msg::NodeState::STATE_INACTIVE;
  const std::string name = status.name().to_string();
  if (running && status.role() == walk::msg::NodeRole::ROLE_CONTROLLER && !is_controller(name)) {
    controllers_.push_back(name);
  }
  if (state == walk::msg::NodeState::STATE_FINALIZED || state == walk::msg::NodeState::STATE_ERROR) {
    on_gone(status.name().to_string());
  }
}

void CorrectionCollector::on_gone(const std::string& name) {
  if (Source* source = find(name)) source->gone = true;
}

bool CorrectionCollector::complete(std::uint64_t tick) const {
  for (std::size_t i = 0; i < count_; ++i) {
    const Source& s = sources_[i];
    if (s.gone || s.dropped) continue;
    if (!s.answered || s.answered_tick < tick) return false;
  }
  return true;
}

walk_control::MixOutput CorrectionCollector::mix(std::uint64_t tick, double dt_s) {
  for (std::size_t i = 0; i < count_; ++i) {
    Source& s = sources_[i];
    const bool delivered = s.has_latest && !s.gone && s.latest.stamp().tick() == tick;
    if (!delivered && !s.gone && !s.dropped) ++drops_;
    s.dropped = !delivered && !s.gone;
    mixer_.set_alive(s.id, delivered);
    if (delivered) mixer_.submit(s.id, to_correction(s.latest));
  }
  return mixer_.mix(dt_s);
}

std::size_t CorrectionCollector::expected_count() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < count_; ++i) n += !sources_[i].gone && !sources_[i].dropped;
  return n;
}

}  // namespace walk_commander
