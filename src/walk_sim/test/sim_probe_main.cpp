// walk_sim_probe: records walk/sensor/state and walk/sim/ground_truth, joined by tick, into a CSV at
// full precision (%.17g), and optionally checks the published bump compressions against the terrain
// geometry (bump_geometry.hpp). Writes when stopped (SIGINT from walk_launch at the end of the run).
//   walk_sim_probe --set csv=/tmp/run.csv [--set bump_check_scenario=config/scenarios/x.yaml]
//                  [--set ground_height_error_m=0]   (the sim's, for the bump check)
// Summary lines go to stdout and to CSV.summary (key=value), for the system test scripts.
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "bump_geometry.hpp"
#include "sim_node_config.hpp"
#include "walk_runtime/node.hpp"

using namespace walk;

namespace {

/// Corners this close to a wedge's footprint edge are not compared (see near_wedge_edge).
constexpr double kEdgeMargin_m = 0.006;

struct Row {
  std::optional<msg::SensorState> sensor;
  std::optional<msg::GroundTruth> truth;
};

walk_sim::Pose to_pose(const msg::Pose& p) {
  return {{p.position().x(), p.position().y(), p.position().z()},
          {p.orientation().w(), p.orientation().x(), p.orientation().y(), p.orientation().z()}};
}

void put(std::FILE* f, double v) { std::fprintf(f, ",%.17g", v); }
void put(std::FILE* f, const msg::Vector3& v) {
  put(f, v.x());
  put(f, v.y());
  put(f, v.z());
}
void put(std::FILE* f, const msg::Pose& p) {
  put(f, p.position());
  put(f, p.orientation().w());
  put(f, p.orientation().x());
  put(f, p.orientation().y());
  put(f, p.orientation().z());
}

void write_header(std::FILE* f) {
  std::fprintf(f, "tick,time_s");
  for (int j = 0; j < 12; ++j) std::fprintf(f, ",q%d", j);
  for (int j = 0; j < 12; ++j) std::fprintf(f, ",dq%d", j);
  for (int k = 0; k < 2; ++k) {
    std::fprintf(f, ",f%d_fx,f%d_fy,f%d_fz,f%d_tx,f%d_ty,f%d_tz", k, k, k, k, k, k);
    std::fprintf(f, ",f%d_bA,f%d_bB,f%d_bC,f%d_bD,f%d_vA,f%d_vB,f%d_vC,f%d_vD", k, k, k, k, k, k, k, k);
  }
  std::fprintf(f, ",imu_qw,imu_qx,imu_qy,imu_qz,imu_wx,imu_wy,imu_wz,imu_ax,imu_ay,imu_az");
  std::fprintf(f, ",base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz,com_x,com_y,com_z");
  for (int k = 0; k < 2; ++k) std::fprintf(f, ",gt%d_fz,gt%d_sole_h", k, k);
  for (int k = 0; k < 2; ++k)
    std::fprintf(f, ",foot%d_x,foot%d_y,foot%d_z,foot%d_qw,foot%d_qx,foot%d_qy,foot%d_qz", k, k, k, k, k, k, k);
  std::fprintf(f, "\n");
}

void write_row(std::FILE* f, std::uint64_t tick, const msg::SensorState& s, const msg::GroundTruth& t) {
  std::fprintf(f, "%llu,%.17g", static_cast<unsigned long long>(tick), s.stamp().time_s());
  for (double q : s.joint_position()) put(f, q);
  for (double dq : s.joint_velocity()) put(f, dq);
  for (const auto& foot : s.feet()) {
    put(f, foot.ankle_wrench().force());
    put(f, foot.ankle_wrench().torque());
    for (double b : foot.bump_compression_m()) put(f, b);
    for (bool v : foot.bump_valid()) put(f, v ? 1.0 : 0.0);
  }
  const auto& imu = s.imu();
  put(f, imu.orientation().w());
  put(f, imu.orientation().x());
  put(f, imu.orientation().y());
  put(f, imu.orientation().z());
  put(f, imu.angular_velocity());
  put(f, imu.linear_acceleration());
  put(f, t.base_pose());
  put(f, t.com());
  for (int k = 0; k < 2; ++k) {
    put(f, t.contact_wrench()[k].force().z());
    put(f, t.sole_height_m()[k]);
  }
  for (int k = 0; k < 2; ++k) put(f, t.foot_pose()[k]);
  std::fprintf(f, "\n");
}

bool same_payload(const msg::SensorState& a, const msg::SensorState& b) { return a == b; }

}  // namespace

int main(int argc, char** argv) {
  try {
    runtime::NodeRuntime node(runtime::parse_node_args(argc, argv, "probe"));
    const auto cfg = node.load_config();
    const std::string csv_path = cfg.text("csv");
    const std::string bump_scenario = cfg.text_or("bump_check_scenario", "");
    const double ground_error_m = cfg.number_or("ground_height_error_m", 0.0, -0.05, 0.05);
    cfg.finish();
    std::optional<walk_sim::Terrain> terrain;
    if (!bump_scenario.empty()) {
      terrain = walk_sim::randomised(walk_sim::node::load_scenario(bump_scenario).terrain);
      terrain->ground_height_error_m = ground_error_m;
    }

    std::map<std::uint64_t, Row> rows;
    unsigned long duplicates = 0, duplicate_mismatches = 0;
    runtime::Inbox<msg::SensorState, 64> sensors;
    runtime::Inbox<msg::GroundTruth, 64> truths;
    runtime::Reader<msg::SensorState> sensor_reader(node.dds(), topics::kSensorState, [&](const msg::SensorState& s) {
      sensors.push(s);
      node.loop().notify();
    });
    runtime::Reader<msg::GroundTruth> truth_reader(node.dds(), topics::kGroundTruth, [&](const msg::GroundTruth& t) {
      truths.push(t);
      node.loop().notify();
    });
    node.configured();
    const auto drain = [&] {
      sensors.drain([&](const msg::SensorState& s) {
        Row& row = rows[s.stamp().tick()];
        if (row.sensor) {
          ++duplicates;
          if (!same_payload(*row.sensor, s)) ++duplicate_mismatches;
        } else {
          row.sensor = s;
        }
        node.record_tick(s.stamp().tick());
      });
      truths.drain([&](const msg::GroundTruth& t) { rows[t.stamp().tick()].truth = t; });
    };
    node.spin(drain, 0.05);
    drain();

    std::FILE* csv = std::fopen(csv_path.c_str(), "w");
    if (!csv) throw std::runtime_error(csv_path + ": cannot write");
    write_header(csv);
    unsigned long joined = 0, in_travel = 0, on_obstacle = 0, near_edge = 0;
    double max_bump_error = 0.0;
    walk_sim::Terrain flat;
    if (terrain) flat.ground_height_error_m = terrain->ground_height_error_m;
    for (const auto& [tick, row] : rows) {
      if (!row.sensor || !row.truth) continue;
      ++joined;
      write_row(csv, tick, *row.sensor, *row.truth);
      if (!terrain) continue;
      for (int k = 0; k < 2; ++k) {
        const auto pose = to_pose(row.truth->foot_pose()[k]);
        const auto expected = walk_sim::test::expected_compressions(*terrain, pose);
        const auto on_flat = walk_sim::test::expected_compressions(flat, pose);
        const auto corners = walk_sim::test::corners_in_world(pose);
        const auto down = walk_sim::test::sole_down(pose);
        for (int c = 0; c < 4; ++c) {
          if (!row.sensor->feet()[k].bump_valid()[c]) continue;
          if (walk_sim::test::ray_near_wedge_edge(*terrain, corners[c], down, kEdgeMargin_m)) {
            ++near_edge;
            continue;
          }
          const double error = std::abs(row.sensor->feet()[k].bump_compression_m()[c] - expected[c]);
          max_bump_error = std::max(max_bump_error, error);
          const bool travel = expected[c] > 0.0005 && expected[c] < 0.0195;
          in_travel += travel;
          on_obstacle += travel && std::abs(expected[c] - on_flat[c]) > 0.001;
        }
      }
    }
    std::fclose(csv);
    const std::uint64_t first = rows.empty() ? 0 : rows.begin()->first;
    const std::uint64_t last = rows.empty() ? 0 : rows.rbegin()->first;
    std::FILE* summary = std::fopen((csv_path + ".summary").c_str(), "w");
    for (std::FILE* out : {stdout, summary}) {
      if (!out) continue;
      std::fprintf(out, "rows=%lu\nfirst_tick=%llu\nlast_tick=%llu\nduplicates=%lu\nduplicate_mismatches=%lu\n", joined,
                   static_cast<unsigned long long>(first), static_cast<unsigned long long>(last), duplicates,
                   duplicate_mismatches);
      if (terrain) {
        std::fprintf(out,
                     "bump_in_travel=%lu\nbump_on_obstacle=%lu\nbump_near_edge_skipped=%lu\nbump_max_error_m=%.6g\n",
                     in_travel, on_obstacle, near_edge, max_bump_error);
      }
    }
    if (summary) std::fclose(summary);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk_sim_probe: %s\n", e.what());
    return 2;
  }
}
