#include "robot_tree_writer.hpp"

#include <cmath>
#include <stdexcept>

#include "mjcf_text.hpp"
#include "terrain_mjcf.hpp"

namespace walk_sim {
namespace {

using mjcf::num;
using mjcf::nums;

Eigen::Vector3d to_eigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }
Eigen::Quaterniond to_eigen(const urdf::Rotation& r) { return {r.w, r.x, r.y, r.z}; }

std::string pos_quat(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  return "pos=\"" + nums({p.x(), p.y(), p.z()}) + "\" quat=\"" + nums({q.w(), q.x(), q.y(), q.z()}) + "\"";
}

bool is_bump_corner(const std::string& name) {
  for (const auto& foot : kBumpFrames)
    for (const char* corner : foot)
      if (name == corner) return true;
  return false;
}

bool has_mass(const urdf::Link& link) { return link.inertial && link.inertial->mass > 0.0; }

/// MJCF type and size of a URDF primitive; false for meshes.
bool primitive(const urdf::Geometry& geometry, std::string& type, std::string& size) {
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      type = "box";
      size = nums({box.dim.x / 2, box.dim.y / 2, box.dim.z / 2});
      return true;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      type = "cylinder";
      size = nums({cylinder.radius, cylinder.length / 2});
      return true;
    }
    case urdf::Geometry::SPHERE:
      type = "sphere";
      size = num(static_cast<const urdf::Sphere&>(geometry).radius);
      return true;
    default: return false;
  }
}

}  // namespace

void RobotTreeWriter::write(std::ostringstream& out) const {
  const urdf::Link& root = *model_.getRoot();
  out << "    <body name=\"" << root.name << "\" pos=\"0 0 1\">\n"
      << "      <freejoint name=\"" << root.name << "_free\"/>\n";
  write_link_contents(out, root, Frame{}, true, 3);
  out << "    </body>\n";
}

void RobotTreeWriter::write_body(std::ostringstream& out, const urdf::Link& link, const Frame& in_parent,
                                 const urdf::Joint* joint, int depth) const {
  const std::string pad(2 * depth, ' ');
  out << pad << "<body name=\"" << link.name << "\" " << pos_quat(in_parent.position, in_parent.rotation) << ">\n";
  if (joint != nullptr && joint->type != urdf::Joint::FIXED) write_hinge(out, *joint, pad + "  ");
  write_link_contents(out, link, Frame{}, true, depth + 1);
  out << pad << "</body>\n";
}

void RobotTreeWriter::write_link_contents(std::ostringstream& out, const urdf::Link& link, const Frame& frame_in_body,
                                          bool is_body_link, int depth) const {
  const std::string pad(2 * depth, ' ');
  if (is_body_link) write_inertial(out, link, pad);
  write_geoms(out, link, frame_in_body, pad);
  write_sites(out, link, frame_in_body, pad);
  for (const auto& child : link.child_links) {
    const urdf::Joint& joint = *child->parent_joint;
    const auto& origin = joint.parent_to_joint_origin_transform;
    Frame child_frame;
    child_frame.position = frame_in_body.position + frame_in_body.rotation * to_eigen(origin.position);
    child_frame.rotation = frame_in_body.rotation * to_eigen(origin.rotation).normalized();
    if (joint.type == urdf::Joint::FIXED && !has_mass(*child)) {
      write_link_contents(out, *child, child_frame, false, depth);
    } else {
      write_body(out, *child, child_frame, &joint, depth);
    }
  }
}

void RobotTreeWriter::write_inertial(std::ostringstream& out, const urdf::Link& link, const std::string& pad) const {
  if (!has_mass(link)) return;
  const urdf::Inertial& in = *link.inertial;
  // MJCF forbids quat together with fullinertia: express the tensor in the link frame instead.
  Eigen::Matrix3d inertia;
  inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Matrix3d r = to_eigen(in.origin.rotation).normalized().toRotationMatrix();
  const Eigen::Matrix3d i_link = r * inertia * r.transpose();
  const Eigen::Vector3d com = to_eigen(in.origin.position);
  out << pad << "<inertial pos=\"" << nums({com.x(), com.y(), com.z()}) << "\" mass=\"" << num(in.mass)
      << "\" fullinertia=\""
      << nums({i_link(0, 0), i_link(1, 1), i_link(2, 2), i_link(0, 1), i_link(0, 2), i_link(1, 2)}) << "\"/>\n";
}

void RobotTreeWriter::write_geoms(std::ostringstream& out, const urdf::Link& link, const Frame& frame_in_body,
                                  const std::string& pad) const {
  const auto pose_of = [&frame_in_body](const urdf::Pose& origin) {
    return pos_quat(frame_in_body.position + frame_in_body.rotation * to_eigen(origin.position),
                    frame_in_body.rotation * to_eigen(origin.rotation).normalized());
  };
  const ContactParams& contact = options_.contact;
  std::string type, size;
  for (std::size_t i = 0; i < link.collision_array.size(); ++i) {
    const urdf::Collision& collision = *link.collision_array[i];
    if (!collision.geometry || !primitive(*collision.geometry, type, size)) {
      throw std::runtime_error("link '" + link.name + "': collision geometry must be a box, cylinder or sphere");
    }
    const std::string name = collision.name.empty() ? link.name + "_collision_" + std::to_string(i) : collision.name;
    out << pad << "<geom name=\"" << name << "\" type=\"" << type << "\" size=\"" << size << "\" "
        << pose_of(collision.origin) << " contype=\"" << kRobotContype << "\" conaffinity=\"" << kRobotConaffinity
        << "\" group=\"" << kRobotGeomGroup << "\" condim=\"3\" friction=\"0.01 0.005 0.0001\" solref=\""
        << nums({contact.solref_timeconst_s, contact.solref_dampratio}) << "\" solimp=\""
        << nums({contact.solimp[0], contact.solimp[1], contact.solimp[2]}) << "\" rgba=\"0.2 0.2 0.25 1\"/>\n";
  }
  for (std::size_t i = 0; i < link.visual_array.size(); ++i) {
    const urdf::Visual& visual = *link.visual_array[i];
    if (!visual.geometry || !primitive(*visual.geometry, type, size)) continue;  // meshes: not drawn
    std::string rgba = "0.7 0.7 0.7 1";
    if (visual.material) {
      const urdf::Color& c = visual.material->color;
      rgba = nums({c.r, c.g, c.b, c.a > 0 ? c.a : 1.0});
    }
    out << pad << "<geom name=\"" << link.name << "_visual_" << i << "\" type=\"" << type << "\" size=\"" << size
        << "\" " << pose_of(visual.origin) << " contype=\"0\" conaffinity=\"0\" group=\"" << kRobotGeomGroup
        << "\" rgba=\"" << rgba << "\"/>\n";
  }
}

void RobotTreeWriter::write_sites(std::ostringstream& out, const urdf::Link& link, const Frame& frame_in_body,
                                  const std::string& pad) const {
  out << pad << "<site name=\"" << link.name << "\" " << pos_quat(frame_in_body.position, frame_in_body.rotation)
      << " size=\"0.005\"/>\n";
  if (!is_bump_corner(link.name)) return;
  // Ray origin above the corner along the sole normal; the site's +z points down the sole's -z.
  const Eigen::Vector3d ray_origin =
      frame_in_body.position + frame_in_body.rotation * Eigen::Vector3d(0, 0, options_.bump_ray_offset_m);
  const Eigen::Quaterniond down =
      frame_in_body.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  out << pad << "<site name=\"" << bump_ray_site_name(link.name) << "\" " << pos_quat(ray_origin, down)
      << " size=\"0.003\" rgba=\"1 0 0 1\"/>\n";
}

void RobotTreeWriter::write_hinge(std::ostringstream& out, const urdf::Joint& joint, const std::string& pad) const {
  const JointDynamics& dyn = options_.joints;
  out << pad << "<joint name=\"" << joint.name << "\" type=\"hinge\" pos=\"0 0 0\" axis=\""
      << nums({joint.axis.x, joint.axis.y, joint.axis.z}) << "\" armature=\"" << num(dyn.armature_kgm2)
      << "\" damping=\"" << num(dyn.damping_nms_per_rad) << "\"";
  if (joint.type == urdf::Joint::REVOLUTE && joint.limits) {
    out << " limited=\"true\" range=\"" << nums({joint.limits->lower, joint.limits->upper}) << "\"";
  } else {
    out << " limited=\"false\"";
  }
  out << "/>\n";
  write_flex(out, joint, pad);
}

// A second hinge on the same axis in the same body: the link turns by the drive's angle plus the
// spring's deflection; the actuator and the encoder act on the first (docs/decisions.md).
void RobotTreeWriter::write_flex(std::ostringstream& out, const urdf::Joint& joint, const std::string& pad) const {
  const Compliance& c = options_.compliance;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (joint.name != kJointNames[j] || c.scale <= 0.0 || c.stiffness_nm_per_rad[j] <= 0.0) continue;
    out << pad << "<joint name=\"" << flex_joint_name(kJointNames[j]) << "\" type=\"hinge\" pos=\"0 0 0\" axis=\""
        << nums({joint.axis.x, joint.axis.y, joint.axis.z}) << "\" stiffness=\""
        << num(c.stiffness_nm_per_rad[j] / c.scale) << "\" damping=\"" << num(c.damping_nms_per_rad[j])
        << "\" armature=\"" << num(c.armature_kgm2) << "\" springref=\"0\" limited=\"false\"/>\n";
  }
  write_axial(out, joint, pad);
}

// In each foot's body, after its ankle roll: a slide along the ankle frame's z, so the sole sits closer to the ankle
// under load.
void RobotTreeWriter::write_axial(std::ostringstream& out, const urdf::Joint& joint, const std::string& pad) const {
  const Compliance& c = options_.compliance;
  if (c.scale <= 0.0 || c.foot_axial_stiffness_n_per_m <= 0.0) return;
  if (joint.child_link_name != kFootLinks[0] && joint.child_link_name != kFootLinks[1]) return;
  out << pad << "<joint name=\"" << axial_joint_name(joint.name.c_str())
      << "\" type=\"slide\" pos=\"0 0 0\" axis=\"0 0 1\""
      << " stiffness=\"" << num(c.foot_axial_stiffness_n_per_m / c.scale) << "\" damping=\""
      << num(c.foot_axial_damping_ns_per_m) << "\" armature=\"" << num(c.foot_axial_armature_kg)
      << "\" springref=\"0\" limited=\"false\"/>\n";
}

}  // namespace walk_sim
