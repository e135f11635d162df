// walk_play FILE.mcap [--rate X | --fast] [--topics a,b,...] [--wait S]
// Re-publishes a recording on its topics (WALK_DOMAIN_ID as every process). --topics takes '*'
// wildcards; by default every recorded topic is played except walk/node/request and
// walk/planner/command, which would act on a live system (name them, or '*', to play them too).
// --wait: seconds to wait for a reader on every topic before the first message (default 3).
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "walk_record/node/player.hpp"
#include "walk_runtime/command_line.hpp"
#include "walk_runtime/event_loop.hpp"

using namespace walk;
using walk_record::node::PlayOptions;

namespace {

struct PlayArgs {
  std::string file;
  PlayOptions options;
};

// Parses the command line; nullopt: main returns `exit_code` (--help, --version, a usage error).
std::optional<PlayArgs> parse_args(int argc, char** argv, int& exit_code) {
  PlayArgs args;
  std::string topics;
  CLI::App app(
      "Re-publishes a recording on its topics (WALK_DOMAIN_ID as every process). By default every "
      "recorded topic is played except walk/node/request and walk/planner/command, which would act on "
      "a live system (name them in --topics, or '*', to play them too).",
      "walk_play");
  runtime::set_up_command_line(app);
  app.add_option("FILE.mcap", args.file, "the recording")->required();
  auto* rate = app.add_option("--rate", args.options.rate, "playback speed factor")->check(runtime::number_above(0.0));
  app.add_flag("--fast", args.options.fast, "as fast as the readers acknowledge")->excludes(rate);
  app.add_option("--topics", topics, "comma-separated topics to play, '*' wildcards (default: all but commands)");
  app.add_option("--wait", args.options.wait_for_readers_s, "seconds to wait for a reader on every topic")
      ->check(runtime::number_above(0.0));
  if (const auto code = runtime::parse_command_line(app, argc, argv)) {
    exit_code = *code;
    return std::nullopt;
  }
  const std::vector<std::string> commands{"walk/node/request", "walk/planner/command"};
  const auto selected = walk_record::node::split_list(topics);
  args.options.selection = selected.empty() ? walk_record::node::TopicSelection({}, commands)
                                            : walk_record::node::TopicSelection(selected, {});
  return args;
}

}  // namespace

// Failures are reported and returned as exit codes; an exception that still escapes (allocation, the
// standard library) ends the program through std::terminate, with its message.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  int exit_code = 0;
  const auto parsed = parse_args(argc, argv, exit_code);
  if (!parsed) return exit_code;
  const PlayArgs& args = *parsed;
  try {
    runtime::EventLoop loop;  // before any DDS thread: SIGINT stops the replay cleanly
    walk_record::mcap::McapReader reader;
    const auto opened = reader.open(args.file);
    if (!opened) throw std::runtime_error(opened.message());
    runtime::Participant participant("walk_play", runtime::domain_id_from_env());
    walk_record::node::Player player(participant, reader, args.options);
    const auto played = player.play([&](double s) { return s > 0.0 ? loop.wait(s) : !loop.stopping(); });
    if (!played) throw std::runtime_error(played.status().message());
    const auto& report = played.value();
    for (const auto& topic : report.skipped_topics) std::fprintf(stderr, "walk_play: not played: %s\n", topic.c_str());
    for (const auto& topic : report.topics_without_reader)
      std::fprintf(stderr, "walk_play: no reader on %s\n", topic.c_str());
    std::printf("walk_play: %llu messages written, %llu refused, %llu not acknowledged%s\n",
                static_cast<unsigned long long>(report.written), static_cast<unsigned long long>(report.failed),
                static_cast<unsigned long long>(report.unacknowledged), report.interrupted ? " (interrupted)" : "");
    return report.failed == 0 && report.unacknowledged == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk_play: %s\n", e.what());
    return 2;
  }
}
