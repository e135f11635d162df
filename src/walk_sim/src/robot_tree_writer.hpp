#pragma once
// Writes the URDF kinematic tree as nested MJCF bodies (see MjcfBuilder for the mapping).
#include <urdf_model/model.h>

#include <Eigen/Geometry>
#include <sstream>
#include <string>

#include "walk_sim/mjcf_builder.hpp"

namespace walk_sim {

class RobotTreeWriter {
 public:
  RobotTreeWriter(const urdf::ModelInterface& model, const MjcfOptions& options) : model_(model), options_(options) {}

  /// Appends the pelvis body (with a freejoint) and everything below it.
  void write(std::ostringstream& out) const;

 private:
  /// Pose of a frame inside the MJCF body that carries it.
  struct Frame {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  };

  void write_body(std::ostringstream& out, const urdf::Link& link, const Frame& in_parent, const urdf::Joint* joint,
                  int depth) const;
  /// Contents of a body: the link's own inertial and geoms, then its children. Massless links on
  /// fixed joints are folded into the body as sites (frame_in_body = their pose in it).
  void write_link_contents(std::ostringstream& out, const urdf::Link& link, const Frame& frame_in_body,
                           bool is_body_link, int depth) const;
  void write_inertial(std::ostringstream& out, const urdf::Link& link, const std::string& pad) const;
  void write_geoms(std::ostringstream& out, const urdf::Link& link, const Frame& frame_in_body,
                   const std::string& pad) const;
  void write_sites(std::ostringstream& out, const urdf::Link& link, const Frame& frame_in_body,
                   const std::string& pad) const;
  void write_hinge(std::ostringstream& out, const urdf::Joint& joint, const std::string& pad) const;
  void write_flex(std::ostringstream& out, const urdf::Joint& joint, const std::string& pad) const;
  void write_axial(std::ostringstream& out, const urdf::Joint& joint, const std::string& pad) const;

  const urdf::ModelInterface& model_;
  const MjcfOptions& options_;
};

}  // namespace walk_sim
