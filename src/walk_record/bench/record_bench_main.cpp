// walk_record_bench [--duration S] [--rate HZ] [--out DIR] [--recorder EXE]
// Starts a recorder process (walk_record), publishes SensorState, GroundTruth, GaitReference,
// JointCommand and three controllers' Corrections at --rate (default 1000 Hz), node statuses at 2 Hz,
// launcher status at 5 Hz, a request and a reply per second and a walk command every 5 s, for
// --duration seconds (default 60); then stops the recorder with SIGINT and reports, per topic,
// published vs recorded messages (and the totals, messages/s), and the recorder's CPU time over wall
// time (steady state from /proc while publishing, and getrusage over its whole life). Exit 0 when
// nothing was lost.
// Samples come from bench_samples.hpp, so the file is also a conformance input (verify_recording.mjs --bench).
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "bench_samples.hpp"
#include "walk_record/mcap_reader.hpp"
#include "walk_record/node/topic_selection.hpp"
#include "walk_runtime/dds_io.hpp"
#include "walk_runtime/event_loop.hpp"

extern char** environ;
using namespace walk;
namespace bench = walk_record::bench;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kNodes = 6;
constexpr int kControllers = 3;
constexpr const char* kRecorderName = "bench_recorder";

struct BenchArgs {
  double duration_s = 60.0;
  double rate_hz = 1000.0;
  std::string out_dir = "/tmp/walk_record_bench";
  std::string recorder = "walk_record";
};

BenchArgs parse_args(int argc, char** argv) {
  BenchArgs args;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--duration")
      args.duration_s = std::atof(argv[i + 1]);
    else if (key == "--rate")
      args.rate_hz = std::atof(argv[i + 1]);
    else if (key == "--out")
      args.out_dir = argv[i + 1];
    else if (key == "--recorder")
      args.recorder = argv[i + 1];
    else
      throw std::invalid_argument("unexpected argument " + key);
  }
  if (argc % 2 == 0) throw std::invalid_argument(std::string("missing value after ") + argv[argc - 1]);
  if (!(args.duration_s > 0.0) || !(args.rate_hz >= 10.0 && args.rate_hz <= 5000.0)) {
    throw std::invalid_argument("--duration must be > 0 and --rate in [10, 5000]");
  }
  return args;
}

template <class T>
struct Channel {
  Channel(runtime::Participant& p, const topics::Topic<T>& topic) : name(topic.name), writer(p, topic) {}
  void write(const T& m) { published += writer.write(m) ? 1 : 0; }
  std::string name;
  runtime::Writer<T> writer;
  std::uint64_t published = 0;
};

// user + system CPU seconds of a live process, from /proc (clock-tick resolution).
double cpu_seconds_of(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  if (close == std::string::npos) return 0.0;
  std::vector<std::string> fields;
  std::string field;
  for (char c : text.substr(close + 2)) {
    if (c == ' ') {
      fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  // After ") ": state is field 0, utime field 11, stime field 12.
  if (fields.size() < 13) return 0.0;
  return (std::atof(fields[11].c_str()) + std::atof(fields[12].c_str())) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

pid_t spawn_recorder(const BenchArgs& args, const std::string& file) {
  std::vector<std::string> argv_text{args.recorder,    "--name", kRecorderName,   "--set",
                                     "output=" + file, "--set",  "overwrite=true"};
  std::vector<char*> argv;
  argv.reserve(argv_text.size() + 1);
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, args.recorder.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error("cannot start " + args.recorder);
  }
  return pid;
}

// Messages per topic in the file; the recorder's own statuses are left out of walk/node/status.
std::map<std::string, std::uint64_t> recorded_counts(const std::string& file) {
  walk_record::mcap::McapReader reader;
  const auto opened = reader.open(file);
  if (!opened) throw std::runtime_error(opened.message());
  std::map<std::string, std::uint64_t> counts;
  msg::NodeStatusPubSubType status_type;
  msg::NodeStatus status;
  auto cursor = reader.messages();
  for (walk_record::mcap::MessageView m; cursor.next(m);) {
    const std::string& topic = reader.channels().at(m.channel_id).topic;
    if (topic == topics::kNodeStatus.name) {
      eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(m.size));
      std::copy(m.data, m.data + m.size, payload.data);
      payload.length = static_cast<uint32_t>(m.size);
      if (status_type.deserialize(&payload, &status) && status.name() == kRecorderName) continue;
    }
    ++counts[topic];
  }
  if (!cursor.status()) throw std::runtime_error(cursor.status().message());
  return counts;
}

}  // namespace

// Failures are reported and returned as exit codes; an exception that still escapes (allocation, the
// standard library) ends the program through std::terminate, with its message.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  BenchArgs args;
  try {
    args = parse_args(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk_record_bench: %s\n", e.what());
    return 2;
  }
  const std::string file = args.out_dir + "/bench.mcap";
  std::system(("mkdir -p '" + args.out_dir + "'").c_str());
  runtime::EventLoop loop;
  runtime::Participant participant("walk_record_bench", runtime::domain_id_from_env());
  Channel<msg::SensorState> sensor(participant, topics::kSensorState);
  Channel<msg::GroundTruth> truth(participant, topics::kGroundTruth);
  Channel<msg::GaitReference> reference(participant, topics::kGaitReference);
  Channel<msg::JointCommand> command(participant, topics::kJointCommand);
  Channel<msg::Correction> correction(participant, topics::kCorrection);
  Channel<msg::NodeStatus> status(participant, topics::kNodeStatus);
  Channel<msg::LauncherStatus> launcher(participant, topics::kLauncherStatus);
  Channel<msg::Request> request(participant, topics::kRequest);
  Channel<msg::Reply> reply(participant, topics::kReply);
  Channel<msg::WalkCommand> walk(participant, topics::kWalkCommand);
  Channel<foxglove::FrameTransforms> transforms(participant, topics::kEstimatedTransforms);
  Channel<foxglove::Log> log(participant, topics::kLog);
  Channel<msg::LayerTelemetry> telemetry(participant, topics::kLayerTelemetry);

  const pid_t recorder = spawn_recorder(args, file);
  const auto spawned = Clock::now();
  const bool matched = sensor.writer.wait_for_readers(1, 15) && truth.writer.wait_for_readers(1, 5) &&
                       reference.writer.wait_for_readers(1, 5) && command.writer.wait_for_readers(1, 5) &&
                       correction.writer.wait_for_readers(1, 5) && status.writer.wait_for_readers(1, 5) &&
                       launcher.writer.wait_for_readers(1, 5) && request.writer.wait_for_readers(1, 5) &&
                       reply.writer.wait_for_readers(1, 5) && walk.writer.wait_for_readers(1, 5) &&
                       transforms.writer.wait_for_readers(1, 5) && log.writer.wait_for_readers(1, 5) &&
                       telemetry.writer.wait_for_readers(1, 5);
  if (!matched) {
    kill(recorder, SIGKILL);
    waitpid(recorder, nullptr, 0);
    std::fprintf(stderr, "walk_record_bench: the recorder did not subscribe to every topic within 15 s\n");
    return 1;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the recorder's readers are all up

  const auto ticks = static_cast<std::uint64_t>(args.duration_s * args.rate_hz);
  const auto per_second = static_cast<std::uint64_t>(args.rate_hz);
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / args.rate_hz));
  const double cpu_start = cpu_seconds_of(recorder);
  const auto start = Clock::now();
  auto next = start;
  std::uint64_t tick = 0;
  for (; tick < ticks && !loop.stopping(); ++tick) {
    sensor.write(bench::sensor_state(tick));
    truth.write(bench::ground_truth(tick));
    reference.write(bench::gait_reference(tick));
    command.write(bench::joint_command(tick));
    for (int c = 0; c < kControllers; ++c) correction.write(bench::correction(tick, c));
    for (int c = 0; c < kControllers; ++c) telemetry.write(bench::layer_telemetry(tick, c));
    if (tick % (per_second / 2) == 0) {
      for (int n = 0; n < kNodes; ++n) status.write(bench::node_status(tick, n));
    }
    if (tick % (per_second / 5) == 0) launcher.write(bench::launcher_status(tick));
    if (tick % per_second == 0) {
      request.write(bench::request(tick / per_second));
      reply.write(bench::reply(tick / per_second));
    }
    if (tick % (5 * per_second) == 0) walk.write(bench::walk_command(tick / per_second));
    if (tick % 4 == 0) transforms.write(bench::frame_transforms(tick));
    if (tick % per_second == 0) log.write(bench::log_line(tick / per_second));
    next += period;
    std::this_thread::sleep_until(next);
  }
  const double publish_wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  const double cpu_publishing = cpu_seconds_of(recorder) - cpu_start;
  sensor.writer.wait_for_acks(2.0);
  correction.writer.wait_for_acks(2.0);
  telemetry.writer.wait_for_acks(2.0);
  status.writer.wait_for_acks(2.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(recorder, SIGINT);
  int wait_status = 0;
  rusage usage{};
  wait4(recorder, &wait_status, 0, &usage);
  const double life_s = std::chrono::duration<double>(Clock::now() - spawned).count();
  const double cpu_life = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                          1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);

  std::map<std::string, std::uint64_t> published{
      {sensor.name, sensor.published},         {truth.name, truth.published},
      {reference.name, reference.published},   {command.name, command.published},
      {correction.name, correction.published}, {status.name, status.published},
      {launcher.name, launcher.published},     {request.name, request.published},
      {reply.name, reply.published},           {walk.name, walk.published},
      {transforms.name, transforms.published}, {log.name, log.published},
      {telemetry.name, telemetry.published}};
  int missing_topics = 0;
  std::uint64_t published_total = 0, recorded_total = 0;
  try {
    const auto recorded = recorded_counts(file);
    std::printf("%-30s %10s %10s %8s\n", "topic", "published", "recorded", "missing");
    for (const auto& [topic, count] : published) {
      const auto found = recorded.find(topic);
      const std::uint64_t got = found == recorded.end() ? 0 : found->second;
      std::printf("%-30s %10llu %10llu %8lld\n", topic.c_str(), static_cast<unsigned long long>(count),
                  static_cast<unsigned long long>(got), static_cast<long long>(count) - static_cast<long long>(got));
      if (got != count) ++missing_topics;
      published_total += count;
      recorded_total += got;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk_record_bench: reading %s: %s\n", file.c_str(), e.what());
    return 1;
  }
  std::printf("published %llu ticks in %.2f s (%.1f Hz)\n", static_cast<unsigned long long>(tick), publish_wall_s,
              static_cast<double>(tick) / publish_wall_s);
  std::printf("messages: %llu published, %llu recorded, %lld missing; %.0f messages/s\n",
              static_cast<unsigned long long>(published_total), static_cast<unsigned long long>(recorded_total),
              static_cast<long long>(published_total) - static_cast<long long>(recorded_total),
              static_cast<double>(published_total) / publish_wall_s);
  std::printf("recorder CPU while publishing: %.2f s / %.2f s wall = %.1f%% of one core\n", cpu_publishing,
              publish_wall_s, 100.0 * cpu_publishing / publish_wall_s);
  std::printf("recorder CPU over its life (getrusage): %.2f s / %.2f s wall = %.1f%% of one core\n", cpu_life, life_s,
              100.0 * cpu_life / life_s);
  std::printf("recorder exit status %d; %d topics with missing messages; file %s\n",
              WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1, missing_topics, file.c_str());
  return missing_topics == 0 && WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0 ? 0 : 1;
}
