<?xml version="1.0"?>
<!-- A customer table: 0.8 x 0.8 m top at 0.75 m on a central pedestal with a round foot.
     Frame: floor level, centre of the table. Used twice (KauthamName table1, table2).
     Sections (objects 0.16 m inside the edge the robot faces, 0.20 m left/right of its centre line):
     TABLE1-LEFT / TABLE1-RIGHT and TABLE2-LEFT / TABLE2-RIGHT; see problems/bar/README.md. -->
<robot name="table">
  <link name="table">
    <visual><origin xyz="0 0 0.73" rpy="0 0 0"/><geometry><box size="0.8 0.8 0.04"/></geometry>
      <material name="table_color1"><color rgba="0.60 0.40 0.22 1"/></material></visual>
    <visual><origin xyz="0 0 0.37" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.68"/></geometry>
      <material name="table_color2"><color rgba="0.20 0.20 0.20 1"/></material></visual>
    <visual><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><cylinder radius="0.25" length="0.03"/></geometry>
      <material name="table_color2"><color rgba="0.20 0.20 0.20 1"/></material></visual>
    <collision><origin xyz="0 0 0.73" rpy="0 0 0"/><geometry><box size="0.8 0.8 0.04"/></geometry></collision>
    <collision><origin xyz="0 0 0.37" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.68"/></geometry></collision>
    <collision><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><cylinder radius="0.25" length="0.03"/></geometry></collision>
  </link>
</robot>
