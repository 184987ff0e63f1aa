<?xml version="1.0"?>
<!-- kauthpy example: a 1.2 m bar that must turn to pass a 0.5 m doorway (our own model). -->
<robot name="bar">
  <link name="base">
    <visual>
      <geometry><box size="1.2 0.2 0.2"/></geometry>
      <material name="orange"><color rgba="1.0 0.55 0.1 1"/></material>
    </visual>
    <collision>
      <geometry><box size="1.2 0.2 0.2"/></geometry>
    </collision>
  </link>
</robot>
