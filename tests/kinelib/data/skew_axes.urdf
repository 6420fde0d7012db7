<?xml version="1.0"?>
<!-- A made-up robot for kinelib's URDF reader (tests/kinelib/test_kinelib_urdf.py): joint axes in
     directions that are no coordinate axis, origins with all three rpy angles, every supported joint
     type, a branch and a mimic joint.  Written by hand for kinelib (MIT, like the course). -->
<robot name="skew_axes">
  <link name="base"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="l4"/>
  <link name="tip"/>
  <link name="side"/>
  <link name="side_tip"/>
  <joint name="j1" type="revolute">
    <parent link="base"/> <child link="l1"/>
    <origin xyz="0.01 -0.02 0.1" rpy="0.1 -0.2 0.3"/>
    <axis xyz="0.6 0.8 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <joint name="j2" type="continuous">
    <parent link="l1"/> <child link="l2"/>
    <origin xyz="0.2 0.05 0" rpy="1.2 0.4 -0.7"/>
    <axis xyz="0.48 0.6 0.64"/>
  </joint>
  <joint name="j3" type="prismatic">
    <parent link="l2"/> <child link="l3"/>
    <origin xyz="0 0.15 0.03" rpy="0 0 0"/>
    <axis xyz="0 0.6 -0.8"/>
    <limit lower="-0.05" upper="0.12" effort="10" velocity="1"/>
  </joint>
  <joint name="j4" type="revolute">
    <parent link="l3"/> <child link="l4"/>
    <origin xyz="0.1 0 0" rpy="-0.5 0.25 2.0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
  <joint name="tool" type="fixed">
    <parent link="l4"/> <child link="tip"/>
    <origin xyz="0.03 0.04 0.05" rpy="0.3 0.2 0.1"/>
  </joint>
  <joint name="j5" type="revolute">
    <parent link="l1"/> <child link="side"/>
    <origin xyz="0 0 0.08" rpy="0 1.5707963267948966 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
    <mimic joint="j1" multiplier="-0.5" offset="0.1"/>
  </joint>
  <joint name="side_tool" type="fixed">
    <parent link="side"/> <child link="side_tip"/>
    <origin xyz="0.07 0 0" rpy="0 0 0"/>
  </joint>
</robot>
