<?xml version="1.0"?>
<!--
  Surena V lower limb (12 DoF), authored for this project from design-brief.md section 2 and
  docs/conventions.md. No file was copied; every number below comes from one of these sources:

  From the brief (section 2):
    - joint order per leg: hip yaw (z), hip roll (x), hip pitch (y), knee (y), ankle pitch (y), ankle roll (x)
    - thigh 0.36 m (hip pitch to knee), shank 0.35 m (knee to ankle pitch), ankle to sole 0.055 m
    - hip joints at y = +-0.0975 m (the brief gives 0.0975 to 0.10; we take 0.0975)
    - hip yaw joint to hip roll axis 0.11 m
    - sole 0.25 x 0.17 m: 0.16 m in front of the ankle, 0.09 m behind, +-0.085 m sideways
    - bump corners (conventions.md): A (+0.165,+0.075) B (+0.165,-0.075) C (-0.085,-0.075) D (-0.085,+0.075), z = -0.055
    - masses [kg]: pelvis 13.25; per leg hip yaw link 3.17, hip roll link 2.44, thigh (hip pitch link) 5.4,
      shank (knee link) 2.24, ankle pitch link 0.19, foot (ankle roll link) 1.81. Total 43.75 kg.
    - joint ranges [deg], right leg: hip yaw -15.8..9.6, hip roll -32.7..11.7, hip pitch -30.5..32.1,
      knee 0..83.5, ankle pitch -50..40, ankle roll -21..19 (converted to rad, 6 decimals)

  Our choices (not in the brief):
    - pelvis origin (conventions.md): midpoint between the hips at the height of the hip roll axes. The
      hip yaw joint origin sits 0.11 m above it; the yaw, roll and pitch axes of a hip meet in one point
      (0, +-0.0975, 0) in pelvis. The ankle pitch and roll axes meet at the foot link origin.
      With all joints at zero the leg is straight and the ankle is 0.71 m below the pelvis origin.
    - left leg limits mirror the right for every yaw and roll joint (hip yaw, hip roll, ankle roll):
      [lo, hi] -> [-hi, -lo]; pitch joints and the knee are the same on both sides.
    - velocity limit 6 rad/s on every joint; effort limits [N m]: hip yaw 100, hip roll 200,
      hip pitch 200, knee 250, ankle pitch 150, ankle roll 100 (plausible for harmonic-drive joints).
    - inertias are those of uniform solids (hence positive definite and satisfying the triangle inequality):
        pelvis     box 0.16 x 0.30 x 0.14, centre of mass 0.10 m above the pelvis origin
        hip yaw    box 0.10 x 0.08 x 0.11, halfway between the yaw joint and the hip centre
        hip roll   cylinder r 0.05, length 0.10 along y (pitch actuator), at the hip centre
        thigh      cylinder r 0.055, length 0.36 along z, centre of mass at mid-length
        shank      cylinder r 0.045, length 0.35 along z, centre of mass at mid-length
        ankle ptch box 0.06 x 0.06 x 0.04 at the ankle centre
        foot       box 0.25 x 0.17 x 0.05 centred over the sole, (0.035, 0, -0.03)
    - collision: only the two sole boxes (0.25 x 0.17 x 0.02, bottom face at z = -0.055 in the foot frame).
    - massless fixed frames: r_sole/l_sole (0, 0, -0.055 in foot), r_ft/l_ft (foot origin = ankle),
      r_bump_A..D / l_bump_A..D (at the sole surface), imu (pelvis origin).
  Link and joint names are an interface (simulator, kinematics, recorder): keep them stable.
-->
<robot name="surena_v">
  <material name="grey"><color rgba="0.7 0.7 0.72 1"/></material>
  <material name="dark"><color rgba="0.25 0.25 0.3 1"/></material>

  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0.10" rpy="0 0 0"/>
      <mass value="13.25"/>
      <inertia ixx="0.121017" ixy="0" ixz="0" iyy="0.0499083" iyz="0" izz="0.127642"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.10" rpy="0 0 0"/>
      <geometry><box size="0.16 0.30 0.14"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="imu_joint" type="fixed">
    <parent link="pelvis"/>
    <child link="imu"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="imu"/>

  <!-- ===================== right leg ===================== -->
  <joint name="r_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="r_hip_yaw_link"/>
    <origin xyz="0 -0.0975 0.11" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.275762" upper="0.167552" effort="100" velocity="6"/>
  </joint>
  <link name="r_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.055" rpy="0 0 0"/>
      <mass value="3.17"/>
      <inertia ixx="0.00488708" ixy="0" ixz="0" iyy="0.00583808" iyz="0" izz="0.00433233"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.055" rpy="0 0 0"/>
      <geometry><box size="0.10 0.08 0.11"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="r_hip_roll" type="revolute">
    <parent link="r_hip_yaw_link"/>
    <child link="r_hip_roll_link"/>
    <origin xyz="0 0 -0.11" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.570723" upper="0.204204" effort="200" velocity="6"/>
  </joint>
  <link name="r_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.44"/>
      <inertia ixx="0.00355833" ixy="0" ixz="0" iyy="0.00305" iyz="0" izz="0.00355833"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.10"/></geometry>
      <material name="dark"/>
    </visual>
  </link>

  <joint name="r_hip_pitch" type="revolute">
    <parent link="r_hip_roll_link"/>
    <child link="r_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.532325" upper="0.560251" effort="200" velocity="6"/>
  </joint>
  <link name="r_thigh">
    <inertial>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <mass value="5.4"/>
      <inertia ixx="0.0624038" ixy="0" ixz="0" iyy="0.0624038" iyz="0" izz="0.0081675"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.36"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/>
    <child link="r_shank"/>
    <origin xyz="0 0 -0.36" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.457350" effort="250" velocity="6"/>
  </joint>
  <link name="r_shank">
    <inertial>
      <origin xyz="0 0 -0.175" rpy="0 0 0"/>
      <mass value="2.24"/>
      <inertia ixx="0.0240007" ixy="0" ixz="0" iyy="0.0240007" iyz="0" izz="0.002268"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.35"/></geometry>
      <material name="dark"/>
    </visual>
  </link>

  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_shank"/>
    <child link="r_ankle_pitch_link"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.872665" upper="0.698132" effort="150" velocity="6"/>
  </joint>
  <link name="r_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.19"/>
      <inertia ixx="8.23333e-05" ixy="0" ixz="0" iyy="8.23333e-05" iyz="0" izz="0.000114"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.04"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="r_ankle_roll" type="revolute">
    <parent link="r_ankle_pitch_link"/>
    <child link="r_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.366519" upper="0.331613" effort="100" velocity="6"/>
  </joint>
  <link name="r_foot">
    <inertial>
      <origin xyz="0.035 0 -0.03" rpy="0 0 0"/>
      <mass value="1.81"/>
      <inertia ixx="0.00473617" ixy="0" ixz="0" iyy="0.00980417" iyz="0" izz="0.0137862"/>
    </inertial>
    <visual>
      <origin xyz="0.035 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.25 0.17 0.05"/></geometry>
      <material name="dark"/>
    </visual>
    <!-- Sole plate: bottom face at z = -0.055, toe at x = +0.16, heel at x = -0.09, +-0.085 sideways. -->
    <collision name="r_sole_collision">
      <origin xyz="0.035 0 -0.045" rpy="0 0 0"/>
      <geometry><box size="0.25 0.17 0.02"/></geometry>
    </collision>
  </link>

  <!-- Fixed frames on the right foot (massless). -->
  <joint name="r_sole_joint" type="fixed">
    <parent link="r_foot"/>
    <child link="r_sole"/>
    <origin xyz="0 0 -0.055" rpy="0 0 0"/>
  </joint>
  <link name="r_sole"/>
  <joint name="r_ft_joint" type="fixed">
    <parent link="r_foot"/>
    <child link="r_ft"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_ft"/>
  <joint name="r_bump_A_joint" type="fixed">
    <parent link="r_foot"/>
    <child link="r_bump_A"/>
    <origin xyz="0.165 0.075 -0.055" rpy="0 0 0"/>
  </joint>
  <link name="r_bump_A"/>
  <joint name="r_bump_B_joint" type="fixed">
    <parent link="r_foot"/>
    <child link="r_bump_B"/>
    <origin xyz="0.165 -0.075 -0.055" rpy="0 0 0"/>
  </joint>
  <link name="r_bump_B"/>
  <joint name="r_bump_C_joint" type="fixed">
    <parent link="r_foot"/>
    <child link="r_bump_C"/>
    <origin xyz="-0.085 -0.075 -0.055" rpy="0 0 0"/>
  </joint>
  <link name="r_bump_C"/>
  <joint name="r_bump_D_joint" type="fixed">
    <parent link="r_foot"/>
    <child link="r_bump_D"/>
    <origin xyz="-0.085 0.075 -0.055" rpy="0 0 0"/>
  </joint>
  <link name="r_bump_D"/>

  <!-- ===================== left leg ===================== -->
  <joint name="l_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="l_hip_yaw_link"/>
    <origin xyz="0 0.0975 0.11" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.167552" upper="0.275762" effort="100" velocity="6"/>
  </joint>
  <link name="l_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.055" rpy="0 0 0"/>
      <mass value="3.17"/>
      <inertia ixx="0.00488708" ixy="0" ixz="0" iyy="0.00583808" iyz="0" izz="0.00433233"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.055" rpy="0 0 0"/>
      <geometry><box size="0.10 0.08 0.11"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="l_hip_roll" type="revolute">
    <parent link="l_hip_yaw_link"/>
    <child link="l_hip_roll_link"/>
    <origin xyz="0 0 -0.11" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.204204" upper="0.570723" effort="200" velocity="6"/>
  </joint>
  <link name="l_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.44"/>
      <inertia ixx="0.00355833" ixy="0" ixz="0" iyy="0.00305" iyz="0" izz="0.00355833"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.10"/></geometry>
      <material name="dark"/>
    </visual>
  </link>

  <joint name="l_hip_pitch" type="revolute">
    <parent link="l_hip_roll_link"/>
    <child link="l_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.532325" upper="0.560251" effort="200" velocity="6"/>
  </joint>
  <link name="l_thigh">
    <inertial>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <mass value="5.4"/>
      <inertia ixx="0.0624038" ixy="0" ixz="0" iyy="0.0624038" iyz="0" izz="0.0081675"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.36"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/>
    <child link="l_shank"/>
    <origin xyz="0 0 -0.36" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.457350" effort="250" velocity="6"/>
  </joint>
  <link name="l_shank">
    <inertial>
      <origin xyz="0 0 -0.175" rpy="0 0 0"/>
      <mass value="2.24"/>
      <inertia ixx="0.0240007" ixy="0" ixz="0" iyy="0.0240007" iyz="0" izz="0.002268"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.35"/></geometry>
      <material name="dark"/>
    </visual>
  </link>

  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_shank"/>
    <child link="l_ankle_pitch_link"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.872665" upper="0.698132" effort="150" velocity="6"/>
  </joint>
  <link name="l_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.19"/>
      <inertia ixx="8.23333e-05" ixy="0" ixz="0" iyy="8.23333e-05" iyz="0" izz="0.000114"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.04"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="l_ankle_roll" type="revolute">
    <parent link="l_ankle_pitch_link"/>
    <child link="l_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.331613" upper="0.366519" effort="100" velocity="6"/>
  </joint>
  <link name="l_foot">
    <inertial>
      <origin xyz="0.035 0 -0.03" rpy="0 0 0"/>
      <mass value="1.81"/>
      <inertia ixx="0.00473617" ixy="0" ixz="0" iyy="0.00980417" iyz="0" izz="0.0137862"/>
    </inertial>
    <visual>
      <origin xyz="0.035 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.25 0.17 0.05"/></geometry>
      <material name="dark"/>
    </visual>
    <!-- Sole plate: bottom face at z = -0.055, toe at x = +0.16, heel at x = -0.09, +-0.085 sideways. -->
    <collision name="l_sole_collision">
      <origin xyz="0.035 0 -0.045" rpy="0 0 0"/>
      <geometry><box size="0.25 0.17 0.02"/></geometry>
    </collision>
  </link>

  <!-- Fixed frames on the left foot (massless). -->
  <joint name="l_sole_joint" type="fixed">
    <parent link="l_foot"/>
    <child link="l_sole"/>
    <origin xyz="0 0 -0.055" rpy="0 0 0"/>
  </joint>
  <link name="l_sole"/>
  <joint name="l_ft_joint" type="fixed">
    <parent link="l_foot"/>
    <child link="l_ft"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_ft"/>
  <joint name="l_bump_A_joint" type="fixed">
    <parent link="l_foot"/>
    <child link="l_bump_A"/>
    <origin xyz="0.165 0.075 -0.055" rpy="0 0 0"/>
  </joint>
  <link name="l_bump_A"/>
  <joint name="l_bump_B_joint" type="fixed">
    <parent link="l_foot"/>
    <child link="l_bump_B"/>
    <origin xyz="0.165 -0.075 -0.055" rpy="0 0 0"/>
  </joint>
  <link name="l_bump_B"/>
  <joint name="l_bump_C_joint" type="fixed">
    <parent link="l_foot"/>
    <child link="l_bump_C"/>
    <origin xyz="-0.085 -0.075 -0.055" rpy="0 0 0"/>
  </joint>
  <link name="l_bump_C"/>
  <joint name="l_bump_D_joint" type="fixed">
    <parent link="l_foot"/>
    <child link="l_bump_D"/>
    <origin xyz="-0.085 0.075 -0.055" rpy="0 0 0"/>
  </joint>
  <link name="l_bump_D"/>

</robot>
