// walk_export FILE.mcap OUTDIR
// Writes one CSV per recorded topic (OUTDIR/walk.sensor.state.csv, ...): log_time_ns,
// publish_time_ns, then every field flattened, e.g. feet[0].ankle_wrench.force.z, joint_position[3].
#include <cstdio>

#include "walk_record/node/csv_export.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: walk_export FILE.mcap OUTDIR\n");
    return 2;
  }
  walk_record::mcap::McapReader reader;
  const auto opened = reader.open(argv[1]);
  if (!opened) {
    std::fprintf(stderr, "walk_export: %s\n", opened.message().c_str());
    return 1;
  }
  const auto exported = walk_record::node::export_csv(reader, argv[2]);
  if (!exported) {
    std::fprintf(stderr, "walk_export: %s\n", exported.status().message().c_str());
    return 1;
  }
  int code = 0;
  for (const auto& topic : exported.value()) {
    if (topic.file.empty()) {
      std::printf("%-30s no rows%s\n", topic.topic.c_str(), topic.undecodable ? " (undecodable)" : "");
    } else {
      std::printf("%-30s %8llu rows -> %s\n", topic.topic.c_str(), static_cast<unsigned long long>(topic.rows), topic.file.c_str());
    }
    if (topic.undecodable > 0) {
      std::fprintf(stderr, "walk_export: %s: %llu messages did not decode\n", topic.topic.c_str(),
                   static_cast<unsigned long long>(topic.undecodable));
      code = 1;
    }
  }
  return code;
}
