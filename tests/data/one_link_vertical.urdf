<?xml version="1.0"?>
<!-- Test fixture: one link turning about the vertical axis, its centre of mass on the axis, so
     that gravity exerts no torque, the Coriolis terms vanish and the inertia about the joint is
     izz = 0.5 kg m^2 at every angle: M(q) q'' = u exactly. -->
<robot name="one_link_vertical_fixture">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="10"/>
  </joint>
  <link name="l1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.3" ixy="0" ixz="0" iyy="0.3" iyz="0" izz="0.5"/>
    </inertial>
  </link>
</robot>
