<?xml version="1.0"?>
<!-- Calliope5KP (Tekkotsu, project/ms/config/Calliope5KP.kin) from reference/robots.md's table,
     written by tools/calliope_urdf.py: lengths in metres, angles in radians.  A movable frame X of the
     table is joint X with child link X_link; a fixed frame X is link X below joint X_fixed. -->
<robot name="Calliope5KP">
  <link name="BaseFrame"/>
  <link name="axle"/>
  <link name="WHEEL:L_link"/>
  <link name="WHEEL:R_link"/>
  <link name="NECK:pan_link"/>
  <link name="NECK:tilt_link"/>
  <link name="camera_mount"/>
  <link name="CameraFrame"/>
  <link name="ARM:base_link"/>
  <link name="ARM:shoulder_link"/>
  <link name="ARM:elbow_link"/>
  <link name="ARM:wrist_link"/>
  <link name="ARM:wristrot_link"/>
  <link name="GripperFrame"/>
  <link name="ARM:gripperLeft_link"/>
  <link name="LeftFingerFrame"/>
  <link name="ARM:gripperRight_link"/>
  <link name="RightFingerFrame"/>
  <joint name="axle_fixed" type="fixed">
    <parent link="BaseFrame"/>
    <child link="axle"/>
    <origin xyz="0.0 0.0 0.03" rpy="-1.5707963267948966 0.0 0.0"/>
  </joint>
  <joint name="WHEEL:L" type="continuous">
    <parent link="axle"/>
    <child link="WHEEL:L_link"/>
    <origin xyz="0.0 0.0 0.1305" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="WHEEL:R" type="continuous">
    <parent link="axle"/>
    <child link="WHEEL:R_link"/>
    <origin xyz="0.0 0.0 -0.1305" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="NECK:pan" type="revolute">
    <parent link="BaseFrame"/>
    <child link="NECK:pan_link"/>
    <origin xyz="0.032685000000000006 0.0 0.618774" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="1" velocity="1"/>
  </joint>
  <joint name="NECK:tilt" type="revolute">
    <parent link="NECK:pan_link"/>
    <child link="NECK:tilt_link"/>
    <origin xyz="0.0 0.0 0.062" rpy="1.5707963267948966 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="1" velocity="1"/>
  </joint>
  <joint name="camera_mount_fixed" type="fixed">
    <parent link="NECK:tilt_link"/>
    <child link="camera_mount"/>
    <origin xyz="0.0 0.052311 0.0" rpy="1.5707963267948966 0.0 1.5707963267948966"/>
  </joint>
  <joint name="CameraFrame_fixed" type="fixed">
    <parent link="camera_mount"/>
    <child link="CameraFrame"/>
    <origin xyz="0.0 0.0 0.027569" rpy="0.0 0.0 1.5707963267948966"/>
  </joint>
  <joint name="ARM:base" type="revolute">
    <parent link="BaseFrame"/>
    <child link="ARM:base_link"/>
    <origin xyz="0.09789519487082365 -0.10001266580390436 0.134345" rpy="0.0 0.0 0.08726646259971654"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="1.3089969389957472" effort="1" velocity="1"/>
  </joint>
  <joint name="ARM:shoulder" type="revolute">
    <parent link="ARM:base_link"/>
    <child link="ARM:shoulder_link"/>
    <origin xyz="0.102327 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.9948376736367679" upper="2.6179938779914944" effort="1" velocity="1"/>
  </joint>
  <joint name="ARM:elbow" type="revolute">
    <parent link="ARM:shoulder_link"/>
    <child link="ARM:elbow_link"/>
    <origin xyz="0.14645 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="1" velocity="1"/>
  </joint>
  <joint name="ARM:wrist" type="revolute">
    <parent link="ARM:elbow_link"/>
    <child link="ARM:wrist_link"/>
    <origin xyz="0.12219 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.1642082724729685" upper="2.356194490192345" effort="1" velocity="1"/>
  </joint>
  <joint name="ARM:wristrot" type="revolute">
    <parent link="ARM:wrist_link"/>
    <child link="ARM:wristrot_link"/>
    <origin xyz="0.0 -0.0225 0.0013759999999999998" rpy="-1.5707963267948966 0.0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="1" velocity="1"/>
  </joint>
  <joint name="GripperFrame_fixed" type="fixed">
    <parent link="ARM:wristrot_link"/>
    <child link="GripperFrame"/>
    <origin xyz="0.0 0.0 0.175" rpy="0.0 0.0 0.0"/>
  </joint>
  <joint name="ARM:gripperLeft" type="revolute">
    <parent link="ARM:wristrot_link"/>
    <child link="ARM:gripperLeft_link"/>
    <origin xyz="-0.01725 0.0 0.12644" rpy="1.5707963267948966 0.0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="1" velocity="1"/>
  </joint>
  <joint name="LeftFingerFrame_fixed" type="fixed">
    <parent link="ARM:gripperLeft_link"/>
    <child link="LeftFingerFrame"/>
    <origin xyz="0.014760095101689085 0.08370865900603768 -0.015" rpy="0.0 0.0 1.3962634015954636"/>
  </joint>
  <joint name="ARM:gripperRight" type="revolute">
    <parent link="ARM:wristrot_link"/>
    <child link="ARM:gripperRight_link"/>
    <origin xyz="0.01725 0.0 0.12644" rpy="-1.5707963267948966 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="1" velocity="1"/>
  </joint>
  <joint name="RightFingerFrame_fixed" type="fixed">
    <parent link="ARM:gripperRight_link"/>
    <child link="RightFingerFrame"/>
    <origin xyz="0.014760095101689085 -0.08370865900603768 0.015" rpy="0.0 0.0 -1.3962634015954636"/>
  </joint>
</robot>
