<?xml version="1.0"?>
<!-- The preparation table (bar counter): 0.6 m deep (x), 1.2 m long (y), top surface at 0.90 m.
     Frame: floor level, centre of the counter. A 0.04 m top over a cabinet recessed by 0.05 m.
     Placed along the west wall; the robot works at its east edge (x = +0.30) facing -x.
     Sections (objects 0.16 m inside the east edge): PREP-SECTION1 at y = -0.22,
     PREP-SECTION2 at y = +0.22; the bottle stands between them at y = 0. -->
<robot name="prep_table">
  <link name="prep_table">
    <visual><origin xyz="0 0 0.88" rpy="0 0 0"/><geometry><box size="0.6 1.2 0.04"/></geometry>
      <material name="prep_table_color1"><color rgba="0.30 0.30 0.32 1"/></material></visual>
    <visual><origin xyz="-0.05 0 0.43" rpy="0 0 0"/><geometry><box size="0.5 1.1 0.86"/></geometry>
      <material name="prep_table_color2"><color rgba="0.45 0.25 0.15 1"/></material></visual>
    <collision><origin xyz="0 0 0.88" rpy="0 0 0"/><geometry><box size="0.6 1.2 0.04"/></geometry></collision>
    <collision><origin xyz="-0.05 0 0.43" rpy="0 0 0"/><geometry><box size="0.5 1.1 0.86"/></geometry></collision>
  </link>
</robot>
