// walk_play FILE.mcap [--rate X | --fast] [--topics a,b,...] [--wait S]
// Re-publishes a recording on its topics (WALK_DOMAIN_ID as every process). --topics takes '*'
// wildcards; by default every recorded topic is played except walk/node/request and
// walk/planner/command, which would act on a live system (name them, or '*', to play them too).
// --wait: seconds to wait for a reader on every topic before the first message (default 3).
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "walk_record/node/player.hpp"
#include "walk_runtime/event_loop.hpp"

using namespace walk;
using walk_record::node::PlayOptions;

namespace {

struct PlayArgs {
  std::string file;
  PlayOptions options;
};

double positive_number(const std::string& option, const char* text) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(value > 0.0) || value > 1e6) {
    throw std::invalid_argument(option + ": expected a positive number, got '" + text + "'");
  }
  return value;
}

PlayArgs parse_args(int argc, char** argv) {
  PlayArgs args;
  std::vector<std::string> topics;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--rate" && has_value) {
      args.options.rate = positive_number(arg, argv[++i]);
    } else if (arg == "--fast") {
      args.options.fast = true;
    } else if (arg == "--topics" && has_value) {
      topics = walk_record::node::split_list(argv[++i]);
    } else if (arg == "--wait" && has_value) {
      args.options.wait_for_readers_s = positive_number(arg, argv[++i]);
    } else if (args.file.empty() && arg.rfind("--", 0) != 0) {
      args.file = arg;
    } else {
      throw std::invalid_argument("unexpected argument '" + arg + "'");
    }
  }
  if (args.file.empty()) throw std::invalid_argument("no recording given");
  const std::vector<std::string> commands{"walk/node/request", "walk/planner/command"};
  args.options.selection = topics.empty() ? walk_record::node::TopicSelection({}, commands)
                                          : walk_record::node::TopicSelection(topics, {});
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  PlayArgs args;
  try {
    args = parse_args(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk_play: %s\nusage: walk_play FILE.mcap [--rate X | --fast] [--topics a,b] [--wait S]\n", e.what());
    return 2;
  }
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
    for (const auto& topic : report.topics_without_reader) std::fprintf(stderr, "walk_play: no reader on %s\n", topic.c_str());
    std::printf("walk_play: %llu messages written, %llu refused, %llu not acknowledged%s\n",
                static_cast<unsigned long long>(report.written), static_cast<unsigned long long>(report.failed),
                static_cast<unsigned long long>(report.unacknowledged), report.interrupted ? " (interrupted)" : "");
    return report.failed == 0 && report.unacknowledged == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk_play: %s\n", e.what());
    return 2;
  }
}
