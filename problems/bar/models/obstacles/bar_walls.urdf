<?xml version="1.0"?>
<!-- The bar room: four walls, 0.1 m thick and 2.2 m high, around the floor x 0..6, y 0..5 (inner faces).
     One link, so one static body for the collision world. Frame: the room's south-west floor corner. -->
<robot name="bar_walls">
  <link name="walls">
    <visual><origin xyz="3 -0.05 1.1" rpy="0 0 0"/><geometry><box size="6.2 0.1 2.2"/></geometry>
      <material name="bar_walls_color1"><color rgba="0.85 0.80 0.70 1"/></material></visual>
    <visual><origin xyz="3 5.05 1.1" rpy="0 0 0"/><geometry><box size="6.2 0.1 2.2"/></geometry>
      <material name="bar_walls_color1"><color rgba="0.85 0.80 0.70 1"/></material></visual>
    <visual><origin xyz="-0.05 2.5 1.1" rpy="0 0 0"/><geometry><box size="0.1 5 2.2"/></geometry>
      <material name="bar_walls_color1"><color rgba="0.85 0.80 0.70 1"/></material></visual>
    <visual><origin xyz="6.05 2.5 1.1" rpy="0 0 0"/><geometry><box size="0.1 5 2.2"/></geometry>
      <material name="bar_walls_color1"><color rgba="0.85 0.80 0.70 1"/></material></visual>
    <collision><origin xyz="3 -0.05 1.1" rpy="0 0 0"/><geometry><box size="6.2 0.1 2.2"/></geometry></collision>
    <collision><origin xyz="3 5.05 1.1" rpy="0 0 0"/><geometry><box size="6.2 0.1 2.2"/></geometry></collision>
    <collision><origin xyz="-0.05 2.5 1.1" rpy="0 0 0"/><geometry><box size="0.1 5 2.2"/></geometry></collision>
    <collision><origin xyz="6.05 2.5 1.1" rpy="0 0 0"/><geometry><box size="0.1 5 2.2"/></geometry></collision>
  </link>
</robot>
