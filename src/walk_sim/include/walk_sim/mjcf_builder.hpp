#pragma once
// Builds the MuJoCo model (MJCF text) from the URDF, the single source of truth of the robot.
#include <memory>
#include <string>

#include "walk_sim/sim_config.hpp"
#include "walk_sim/terrain.hpp"

namespace urdf {
class ModelInterface;
}

namespace walk_sim {

/// What the MJCF needs beyond the URDF.
struct MjcfOptions {
  double timestep_s = 0.001;
  PdGains gains;
  JointDynamics joints;
  Compliance compliance;
  ContactParams contact;
  /// The bump rangefinder rays start this far above each corner, inside the foot, and the offset is
  /// subtracted from the reading: a ray starting inside a terrain geom (sole pressed slightly into
  /// the ground) would return "no hit". MuJoCo excludes the ray's own body, so the foot never hides it.
  double bump_ray_offset_m = 0.01;
};

/// URDF -> MJCF. The pelvis gets a freejoint; every revolute joint becomes a limited hinge with a
/// `general` PD actuator (gain kp, affine bias 0 -kp -kd); massless fixed links become sites in
/// their parent body; collision boxes/cylinders/spheres become contact geoms (the soles), visuals
/// become non-colliding geoms. Sensors: jointpos/jointvel per joint, force/torque at r_ft/l_ft,
/// a downward rangefinder per bump corner, framequat/gyro/accelerometer at imu.
class MjcfBuilder {
 public:
  /// Parses the URDF; throws std::runtime_error naming the file or the missing frame.
  explicit MjcfBuilder(const std::string& urdf_path);
  ~MjcfBuilder();
  MjcfBuilder(MjcfBuilder&&) noexcept;
  MjcfBuilder& operator=(MjcfBuilder&&) noexcept;

  /// MJCF text of robot plus terrain (the terrain is used as given: randomise it before).
  std::string build(const MjcfOptions& options, const Terrain& terrain) const;

  const urdf::ModelInterface& urdf_model() const { return *model_; }

 private:
  std::shared_ptr<const urdf::ModelInterface> model_;
};

/// MJCF site name of the ray origin of a bump corner frame (e.g. "r_bump_A_ray").
std::string bump_ray_site_name(const std::string& corner_frame);

}  // namespace walk_sim
