#include "walk_sim/mjcf_builder.hpp"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <sstream>
#include <stdexcept>

#include "mjcf_text.hpp"
#include "robot_tree_writer.hpp"
#include "terrain_mjcf.hpp"

namespace walk_sim {

std::string bump_ray_site_name(const std::string& corner_frame) { return corner_frame + "_ray"; }

namespace {

void require_link(const urdf::ModelInterface& model, const std::string& name, const std::string& path) {
  if (!model.getLink(name)) {
    throw std::runtime_error("URDF " + path + ": required link/frame '" + name + "' is missing");
  }
}

void check_interface_names(const urdf::ModelInterface& model, const std::string& path) {
  if (model.getRoot() == nullptr || model.getRoot()->name != kBaseLink) {
    throw std::runtime_error("URDF " + path + ": root link must be '" + std::string(kBaseLink) + "'");
  }
  for (const char* joint : kJointNames) {
    const auto j = model.getJoint(joint);
    if (!j || j->type != urdf::Joint::REVOLUTE) {
      throw std::runtime_error("URDF " + path + ": revolute joint '" + std::string(joint) + "' is missing");
    }
  }
  require_link(model, kImuFrame, path);
  for (std::size_t f = 0; f < kFootCount; ++f) {
    require_link(model, kFootLinks[f], path);
    require_link(model, kSoleFrames[f], path);
    require_link(model, kFtFrames[f], path);
    for (const char* corner : kBumpFrames[f]) require_link(model, corner, path);
  }
}

void write_header(std::ostringstream& out, const urdf::ModelInterface& model, const MjcfOptions& options) {
  out << "<mujoco model=\"" << model.getName() << "\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      << "  <option timestep=\"" << mjcf::num(options.timestep_s)
      << "\" gravity=\"0 0 -9.81\" integrator=\"Euler\" cone=\"pyramidal\" noslip_iterations=\""
      << options.contact.noslip_iterations << "\"/>\n"
      << "  <size njmax=\"600\" nconmax=\"150\"/>\n"
      << "  <visual><global offwidth=\"1920\" offheight=\"1080\"/>"
         "<quality shadowsize=\"4096\"/></visual>\n"
      << "  <asset>\n"
      << "    <texture name=\"ground_tex\" type=\"2d\" builtin=\"checker\" rgb1=\"0.85 0.85 0.85\" "
         "rgb2=\"0.7 0.7 0.7\" width=\"512\" height=\"512\"/>\n"
      << "    <material name=\"ground_mat\" texture=\"ground_tex\" texrepeat=\"8 8\" "
         "texuniform=\"true\"/>\n"
      << "  </asset>\n";
}

void write_actuators(std::ostringstream& out, const urdf::ModelInterface& model, const MjcfOptions& options) {
  using mjcf::num;
  using mjcf::nums;
  out << "  <actuator>\n";
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const double kp = options.gains.kp_nm_per_rad[i];
    const double kd = options.gains.kd_nms_per_rad[i];
    out << "    <general name=\"" << kJointNames[i] << "_pd\" joint=\"" << kJointNames[i]
        << "\" gaintype=\"fixed\" gainprm=\"" << num(kp) << "\" biastype=\"affine\" biasprm=\"" << nums({0, -kp, -kd})
        << "\"";
    const auto limits = model.getJoint(kJointNames[i])->limits;
    if (options.joints.limit_torque_to_urdf_effort && limits && limits->effort > 0) {
      out << " forcelimited=\"true\" forcerange=\"" << nums({-limits->effort, limits->effort}) << "\"";
    }
    out << "/>\n";
  }
  out << "  </actuator>\n";
}

void write_sensors(std::ostringstream& out) {
  out << "  <sensor>\n";
  for (const char* joint : kJointNames) {
    out << "    <jointpos name=\"" << joint << "_pos\" joint=\"" << joint << "\"/>\n";
    out << "    <jointvel name=\"" << joint << "_vel\" joint=\"" << joint << "\"/>\n";
  }
  for (std::size_t f = 0; f < kFootCount; ++f) {
    const std::string ft = kFtFrames[f];
    out << "    <force name=\"" << ft << "_force\" site=\"" << ft << "\"/>\n";
    out << "    <torque name=\"" << ft << "_torque\" site=\"" << ft << "\"/>\n";
    for (const char* corner : kBumpFrames[f]) {
      out << "    <rangefinder name=\"" << corner << "_range\" site=\"" << bump_ray_site_name(corner) << "\"/>\n";
    }
  }
  const std::string imu = kImuFrame;
  out << "    <framequat name=\"imu_quat\" objtype=\"site\" objname=\"" << imu << "\"/>\n"
      << "    <gyro name=\"imu_gyro\" site=\"" << imu << "\"/>\n"
      << "    <accelerometer name=\"imu_accel\" site=\"" << imu << "\"/>\n"
      << "  </sensor>\n";
}

}  // namespace

MjcfBuilder::MjcfBuilder(const std::string& urdf_path) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_path);
  if (!model) throw std::runtime_error("cannot parse URDF file " + urdf_path);
  check_interface_names(*model, urdf_path);
  model_ = model;
}

MjcfBuilder::~MjcfBuilder() = default;
MjcfBuilder::MjcfBuilder(MjcfBuilder&&) noexcept = default;
MjcfBuilder& MjcfBuilder::operator=(MjcfBuilder&&) noexcept = default;

std::string MjcfBuilder::build(const MjcfOptions& options, const Terrain& terrain) const {
  std::ostringstream out;
  write_header(out, *model_, options);
  out << "  <worldbody>\n"
      << "    <light name=\"sun\" directional=\"true\" pos=\"0 0 5\" dir=\"-0.3 0.2 -1\" "
         "diffuse=\"0.8 0.8 0.8\" castshadow=\"true\"/>\n";
  write_terrain_geoms(out, terrain, options.contact);
  RobotTreeWriter(*model_, options).write(out);
  out << "  </worldbody>\n";
  write_actuators(out, *model_, options);
  write_sensors(out);
  out << "</mujoco>\n";
  return out.str();
}

}  // namespace walk_sim
