<?xml version="1.0"?>
<robot name="bad">
  <link name="l0"/>
  <link name="l1"><inertial><origin xyz="0.5 0 0"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.5 0 0"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j1" type="revolute">
    <parent link="l0"/><child link="l1"/>
    <origin xyz="0 0 0"/><axis xyz="0 0 1"/>
    <limit effort="50" velocity="5" lower="-3" upper="3"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="&#37;s&#x25;n 0 0"/><axis xyz="0 0 1"/>
    <limit effort="50" velocity="5" lower="-3" upper="3"/>
  </joint>
</robot>
