<?xml version="1.0"?>
<!-- kauthpy test model: a one-joint arm, 0.5 m long, turning about z at 0.1 m height. -->
<robot name="arm">
  <link name="base">
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
  </link>
  <joint name="turn" type="revolute">
    <parent link="base"/><child link="beam"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265"/>
  </joint>
  <link name="beam">
    <visual><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.05 0.05"/></geometry></visual>
  </link>
</robot>
