#include "walk_kinematics/robot_model.hpp"

#include "robot_model_validation.hpp"

#include <urdf_parser/urdf_parser.h>

#include <deque>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace walk_kinematics {

namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.translation() << pose.position.x, pose.position.y, pose.position.z;
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
  pose.rotation.getQuaternion(x, y, z, w);
  transform.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  return transform;
}

int actuated_joint_index(const std::string& joint_name) {
  for (int i = 0; i < kJointCount; ++i) {
    if (kJointNames[static_cast<std::size_t>(i)] == joint_name) {
      return i;
    }
  }
  return -1;
}

void read_inertial(const urdf::Link& link, Frame& frame) {
  if (!link.inertial) {
    return;
  }
  const urdf::Inertial& in = *link.inertial;
  const Eigen::Isometry3d link_T_com = to_isometry(in.origin);
  Eigen::Matrix3d inertia_in_com_axes;
  inertia_in_com_axes << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  frame.mass_kg = in.mass;
  frame.com_in_frame = link_T_com.translation();
  frame.inertia_at_com_in_frame = link_T_com.linear() * inertia_in_com_axes * link_T_com.linear().transpose();
}

/// Axis-aligned collision boxes only (a rotated box would not be a sole outline); others are skipped.
void read_collision_boxes(const urdf::Link& link, Frame& frame) {
  for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
    if (!collision || !collision->geometry || collision->geometry->type != urdf::Geometry::BOX) {
      continue;
    }
    const Eigen::Isometry3d link_T_box = to_isometry(collision->origin);
    if (!link_T_box.linear().isIdentity(1e-12)) {
      continue;
    }
    const urdf::Box& box = static_cast<const urdf::Box&>(*collision->geometry);
    frame.collision_boxes.emplace_back(link_T_box.translation(), Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z));
  }
}

}  // namespace

/// Turns a parsed urdf::ModelInterface into a validated RobotModel.
class RobotModelBuilder {
 public:
  static RobotModel build(const urdf::ModelInterface& urdf, const std::string& path) {
    RobotModel model;
    model.source_path_ = path;
    add_frames_parents_first(urdf, model);
    record_joints(urdf, model);
    require_fixed_frames(model);
    for (const Frame& frame : model.frames_) {
      detail::validate_inertial(frame, path);
      model.total_mass_kg_ += frame.mass_kg;
    }
    if (!(model.total_mass_kg_ > 0.0)) {
      throw std::runtime_error(detail::urdf_context(path) + "total mass is zero");
    }
    build_leg_chains(model);
    return model;
  }

 private:
  static void add_frames_parents_first(const urdf::ModelInterface& urdf, RobotModel& model) {
    const urdf::LinkConstSharedPtr root = urdf.getRoot();
    if (!root || root->name != "pelvis") {
      throw std::runtime_error(detail::urdf_context(model.source_path_) + "root link must be 'pelvis', found '" +
                               (root ? root->name : std::string("<none>")) + "'");
    }
    std::deque<std::pair<urdf::LinkConstSharedPtr, int>> pending{{root, -1}};
    while (!pending.empty()) {
      const auto [link, parent] = pending.front();
      pending.pop_front();
      model.frames_.push_back(make_frame(*link, parent, model.source_path_));
      const int index = static_cast<int>(model.frames_.size()) - 1;
      for (const urdf::LinkSharedPtr& child : link->child_links) {
        pending.emplace_back(child, index);
      }
    }
  }

  static Frame make_frame(const urdf::Link& link, int parent, const std::string& path) {
    Frame frame;
    frame.name = link.name;
    frame.parent = parent;
    read_inertial(link, frame);
    read_collision_boxes(link, frame);
    if (parent < 0) {
      return frame;
    }
    const urdf::Joint& joint = *link.parent_joint;
    frame.parent_T_joint = to_isometry(joint.parent_to_joint_origin_transform);
    if (joint.type == urdf::Joint::FIXED) {
      return frame;
    }
    frame.joint_index = actuated_joint_index(joint.name);
    if (joint.type != urdf::Joint::REVOLUTE || frame.joint_index < 0) {
      throw std::runtime_error(detail::urdf_context(path) + "joint '" + joint.name +
                               "' is not one of the 12 revolute joints of docs/conventions.md "
                               "(only those and fixed joints are allowed)");
    }
    frame.axis_in_joint = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
    if (frame.axis_in_joint.norm() < 1e-9) {
      throw std::runtime_error(detail::urdf_context(path) + "joint '" + joint.name + "' has a zero axis");
    }
    frame.axis_in_joint.normalize();
    return frame;
  }

  static void record_joints(const urdf::ModelInterface& urdf, RobotModel& model) {
    std::vector<std::string> joint_names(kJointNames.begin(), kJointNames.end());
    std::string missing;
    for (const std::string& name : joint_names) {
      if (!urdf.getJoint(name)) {
        missing += (missing.empty() ? "" : ", ") + name;
      }
    }
    if (!missing.empty()) {
      throw std::runtime_error(detail::urdf_context(model.source_path_) + "missing joints: " + missing);
    }
    model.joint_child_frame_.fill(-1);
    for (int f = 0; f < model.frame_count(); ++f) {
      const int j = model.frames_[static_cast<std::size_t>(f)].joint_index;
      if (j >= 0) {
        model.joint_child_frame_[static_cast<std::size_t>(j)] = f;
      }
    }
    for (int j = 0; j < kJointCount; ++j) {
      detail::validate_leg_joint(model.frames_, model.joint_child_frame_[static_cast<std::size_t>(j)], j,
                                 model.source_path_);
      const urdf::JointLimitsSharedPtr limits = urdf.getJoint(joint_names[static_cast<std::size_t>(j)])->limits;
      if (!limits) {
        throw std::runtime_error(detail::urdf_context(model.source_path_) + "joint '" +
                                 joint_names[static_cast<std::size_t>(j)] + "' has no <limit>");
      }
      JointLimits& out = model.limits_[static_cast<std::size_t>(j)];
      out = JointLimits{limits->lower, limits->upper, limits->velocity, limits->effort};
      detail::validate_limits(out, j, model.source_path_);
    }
  }

  static void require_fixed_frames(const RobotModel& model) {
    std::vector<std::string> required{"imu"};
    for (const char* prefix : {"r_", "l_"}) {
      for (const char* suffix : {"sole", "ft", "bump_A", "bump_B", "bump_C", "bump_D"}) {
        required.push_back(std::string(prefix) + suffix);
      }
    }
    detail::require_frames_present(model.frames_, required, "fixed frames", model.source_path_);
  }

  static void build_leg_chains(RobotModel& model) {
    for (const Foot leg : {Foot::kRight, Foot::kLeft}) {
      LegChain& chain = model.leg_chains_[index(leg)];
      for (int k = 0; k < kLegJointCount; ++k) {
        const int f =
            model.joint_child_frame_[static_cast<std::size_t>(first_joint_of(leg)) + static_cast<std::size_t>(k)];
        chain.parent_T_joint[static_cast<std::size_t>(k)] = model.frames_[static_cast<std::size_t>(f)].parent_T_joint;
        chain.axis_in_joint[static_cast<std::size_t>(k)] = model.frames_[static_cast<std::size_t>(f)].axis_in_joint;
      }
      model.foot_frame_[index(leg)] =
          model
              .joint_child_frame_[static_cast<std::size_t>(first_joint_of(leg)) + static_cast<std::size_t>(kAnkleRoll)];
    }
  }
};

RobotModel RobotModel::load_urdf_file(const std::string& urdf_path) {
  if (!std::ifstream(urdf_path).good()) {
    throw std::runtime_error(detail::urdf_context(urdf_path) + "cannot open the file");
  }
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(urdf_path);
  if (!urdf) {
    throw std::runtime_error(detail::urdf_context(urdf_path) + "urdfdom could not parse the file");
  }
  return RobotModelBuilder::build(*urdf, urdf_path);
}

std::optional<int> RobotModel::find_frame(const std::string& name) const {
  for (int i = 0; i < frame_count(); ++i) {
    if (frames_[static_cast<std::size_t>(i)].name == name) {
      return i;
    }
  }
  return std::nullopt;
}

int RobotModel::require_frame(const std::string& name) const {
  const std::optional<int> index = find_frame(name);
  if (!index) {
    throw std::runtime_error(detail::urdf_context(source_path_) + "no frame named '" + name + "'");
  }
  return *index;
}

}  // namespace walk_kinematics
