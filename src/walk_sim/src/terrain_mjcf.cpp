#include "terrain_mjcf.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mjcf_text.hpp"

namespace walk_sim {
namespace {

constexpr double kWedgeThicknessM = 0.05;

std::string contact_attributes(const ContactParams& contact, double friction) {
  using mjcf::num;
  using mjcf::nums;
  return " contype=\"" + std::to_string(kTerrainContype) + "\" conaffinity=\"" + std::to_string(kTerrainConaffinity) +
         "\" group=\"" + std::to_string(kTerrainGeomGroup) + "\" condim=\"" +
         (contact.torsional_friction_m > 0.0 ? "4" : "3") + "\" friction=\"" +
         nums({friction, contact.torsional_friction_m, 0.0001}) + "\" solref=\"" +
         nums({contact.solref_timeconst_s, contact.solref_dampratio}) + "\" solimp=\"" +
         nums({contact.solimp[0], contact.solimp[1], contact.solimp[2]}) + "\"";
}

void write_box(std::ostringstream& out, const std::string& name, const BoxObstacle& box, double ground_z,
               const ContactParams& contact) {
  using mjcf::nums;
  out << "    <geom name=\"" << name << "\" type=\"box\" size=\""
      << nums({box.size_x_m / 2, box.size_y_m / 2, box.height_m / 2}) << "\" pos=\""
      << nums({box.centre_x_m, box.centre_y_m, ground_z + box.height_m / 2}) << "\" euler=\""
      << nums({0, 0, box.yaw_rad}) << "\" rgba=\"0.8 0.5 0.3 1\"" << contact_attributes(contact, box.friction)
      << "/>\n";
}

// The box's top face is the incline: its centre lies at half height over the footprint centre,
// tilted by the slope about the axis across the rise; the box hangs below it (into the ground).
// Off the high edge the box's end face leans outward by up to height*tan(slope) at ground level.
void write_wedge(std::ostringstream& out, const std::string& name, const WedgeObstacle& wedge, double ground_z,
                 const ContactParams& contact) {
  using mjcf::nums;
  const double slope = wedge.slope_rad();
  const double incline_length = std::hypot(wedge.length_m, wedge.height_m);
  const double half_t = kWedgeThicknessM / 2;
  // Box centre = top-face centre moved half a thickness along the box's -z (the incline normal).
  const double normal_run = -std::sin(slope);  // normal's horizontal component along the rise
  const double normal_up = std::cos(slope);
  const double run_offset = -half_t * normal_run;
  const double z = ground_z + wedge.height_m / 2 - half_t * normal_up;
  const double c = std::cos(wedge.yaw_rad);
  const double s = std::sin(wedge.yaw_rad);
  double local_x = 0, local_y = 0, half_x = 0, half_y = 0, roll = 0, pitch = 0;
  if (wedge.rise == WedgeRise::kAlongX) {
    local_x = run_offset;
    half_x = incline_length / 2;
    half_y = wedge.width_m / 2;
    pitch = -slope;  // rotating about +y by -slope lifts the +x end
  } else {
    local_y = run_offset;
    half_x = wedge.width_m / 2;
    half_y = incline_length / 2;
    roll = slope;  // rotating about +x by +slope lifts the +y end
  }
  const double x = wedge.centre_x_m + c * local_x - s * local_y;
  const double y = wedge.centre_y_m + s * local_x + c * local_y;
  // MJCF euler defaults to intrinsic xyz: yaw first (about world z), then the tilt in the yawed frame.
  out << "    <body name=\"" << name << "_frame\" pos=\"" << nums({x, y, z}) << "\" euler=\""
      << nums({0, 0, wedge.yaw_rad}) << "\">\n      <geom name=\"" << name << "\" type=\"box\" size=\""
      << nums({half_x, half_y, half_t}) << "\" euler=\"" << nums({roll, pitch, 0}) << "\" rgba=\"0.3 0.6 0.8 1\""
      << contact_attributes(contact, wedge.friction) << "/>\n    </body>\n";
}

}  // namespace

// Ground with a height error: the plane at the lower of 0 and the error, a flat slab up to the higher
// one on the side that is higher (the start if the floor drops, the far side if it rises), and a
// tilted slab for the ramp between them. Slabs reach below the plane, so the surface has no gap.
void write_ground_error(std::ostringstream& out, const Terrain& terrain, const ContactParams& contact) {
  using mjcf::nums;
  const double e = terrain.ground_height_error_m;
  const double x0 = terrain.ground_error_start_x_m;
  const double x1 = x0 + terrain.ground_error_ramp_m;
  const double low = std::min(0.0, e);
  const double high = std::max(0.0, e);
  const double depth = high - low + kWedgeThicknessM;  // slab from `high` down past the plane
  const double flat_from = e < 0.0 ? x0 - 40.0 : x1;
  const double flat_to = e < 0.0 ? x0 : x1 + 40.0;
  out << "    <geom name=\"ground_step\" type=\"box\" size=\"" << nums({(flat_to - flat_from) / 2, 20, depth / 2})
      << "\" pos=\"" << nums({(flat_from + flat_to) / 2, 0, high - depth / 2}) << "\" material=\"ground_mat\""
      << contact_attributes(contact, terrain.ground_friction) << "/>\n";
  const double run = x1 - x0;
  const double incline = std::hypot(run, e);
  const double pitch = -std::atan2(e, run);  // about +y: a negative angle lifts the +x end
  const double half_t = kWedgeThicknessM / 2;
  const double cx = (x0 + x1) / 2 - half_t * (-e / incline);  // top centre minus half a thickness
  const double cz = e / 2 - half_t * (run / incline);         // along the top's normal
  out << "    <geom name=\"ground_ramp\" type=\"box\" size=\"" << nums({incline / 2, 20, half_t}) << "\" pos=\""
      << nums({cx, 0, cz}) << "\" euler=\"" << nums({0, pitch, 0}) << "\" material=\"ground_mat\""
      << contact_attributes(contact, terrain.ground_friction) << "/>\n";
}

// One box per strip, its top at the ground under its centre plus the strip's height, reaching below the
// plane so nothing shows between strips and ground.
void write_unevenness(std::ostringstream& out, const Terrain& terrain, const ContactParams& contact) {
  using mjcf::nums;
  const GroundUnevenness& u = terrain.unevenness;
  const std::vector<double> heights = unevenness_heights(u);
  const double bottom = std::min(0.0, terrain.ground_height_error_m) - 0.01;
  for (std::size_t k = 0; k < heights.size(); ++k) {
    const double x = u.from_x_m + (static_cast<double>(k) + 0.5) * u.strip_m;
    const double top = ground_z_at(terrain, x);  // the ramp there plus this strip's height
    out << "    <geom name=\"floor_strip_" << k << "\" type=\"box\" size=\""
        << nums({u.strip_m / 2, u.half_width_m, (top - bottom) / 2}) << "\" pos=\"" << nums({x, 0, (top + bottom) / 2})
        << "\" material=\"ground_mat\"" << contact_attributes(contact, terrain.ground_friction) << "/>\n";
  }
}

void write_terrain_geoms(std::ostringstream& out, const Terrain& terrain, const ContactParams& contact) {
  using mjcf::nums;
  const double e = terrain.ground_height_error_m;
  out << "    <geom name=\"ground\" type=\"plane\" size=\"40 40 0.1\" pos=\"" << nums({0, 0, std::min(0.0, e)})
      << "\" material=\"ground_mat\"" << contact_attributes(contact, terrain.ground_friction) << "/>\n";
  if (e != 0.0) write_ground_error(out, terrain, contact);
  write_unevenness(out, terrain, contact);
  for (std::size_t i = 0; i < terrain.boxes.size(); ++i) {
    const BoxObstacle& box = terrain.boxes[i];
    write_box(out, "box_" + std::to_string(i), box, ground_z_at(terrain, box.centre_x_m), contact);
  }
  for (std::size_t i = 0; i < terrain.wedges.size(); ++i) {
    const WedgeObstacle& wedge = terrain.wedges[i];
    write_wedge(out, "wedge_" + std::to_string(i), wedge, ground_z_at(terrain, wedge.centre_x_m), contact);
  }
}

}  // namespace walk_sim
