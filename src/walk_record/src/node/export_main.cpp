// walk_export FILE.mcap OUTDIR
// Writes one CSV per recorded topic (OUTDIR/walk.sensor.state.csv, ...): log_time_ns,
// publish_time_ns, then every field flattened, e.g. feet[0].ankle_wrench.force.z, joint_position[3].
#include <cstdio>

#include <string>

#include "walk_record/node/csv_export.hpp"
#include "walk_runtime/command_line.hpp"

// Failures are reported and returned as exit codes; an exception that still escapes (allocation, the
// standard library) ends the program through std::terminate, with its message.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  std::string file, out_dir;
  CLI::App app(
      "Writes one CSV per recorded topic (OUTDIR/walk.sensor.state.csv, ...): log_time_ns, "
      "publish_time_ns, then every field flattened, e.g. feet[0].ankle_wrench.force.z.",
      "walk_export");
  walk::runtime::set_up_command_line(app);
  app.add_option("FILE.mcap", file, "the recording")->required();
  app.add_option("OUTDIR", out_dir, "folder for the CSV files (created; existing files are replaced)")->required();
  if (const auto code = walk::runtime::parse_command_line(app, argc, argv)) return *code;
  walk_record::mcap::McapReader reader;
  const auto opened = reader.open(file);
  if (!opened) {
    std::fprintf(stderr, "walk_export: %s\n", opened.message().c_str());
    return 1;
  }
  const auto exported = walk_record::node::export_csv(reader, out_dir);
  if (!exported) {
    std::fprintf(stderr, "walk_export: %s\n", exported.status().message().c_str());
    return 1;
  }
  int code = 0;
  for (const auto& topic : exported.value()) {
    if (topic.file.empty()) {
      std::printf("%-30s no rows%s\n", topic.topic.c_str(), topic.undecodable ? " (undecodable)" : "");
    } else {
      std::printf("%-30s %8llu rows -> %s\n", topic.topic.c_str(), static_cast<unsigned long long>(topic.rows),
                  topic.file.c_str());
    }
    if (topic.undecodable > 0) {
      std::fprintf(stderr, "walk_export: %s: %llu messages did not decode\n", topic.topic.c_str(),
                   static_cast<unsigned long long>(topic.undecodable));
      code = 1;
    }
  }
  return code;
}
