<?xml version="1.0"?>
<!-- A bottle: body 0.08 m in diameter and 0.22 m high, neck 0.03 m in diameter and 0.08 m high
     (0.30 m in all). Frame: centre of the bottom face; the grasp point is 0.11 m above it (mid-body).
     Used twice in problems/bar/bar.xml: "bottle" (on the preparation table, poured by prepare_drink)
     and "bottle2" (stock, on the shelf's top board). -->
<robot name="bottle">
  <link name="bottle">
    <visual><origin xyz="0 0 0.11" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.22"/></geometry>
      <material name="bottle_color1"><color rgba="0.10 0.45 0.15 1"/></material></visual>
    <visual><origin xyz="0 0 0.26" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.08"/></geometry>
      <material name="bottle_color1"><color rgba="0.10 0.45 0.15 1"/></material></visual>
    <collision><origin xyz="0 0 0.11" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.22"/></geometry></collision>
    <collision><origin xyz="0 0 0.26" rpy="0 0 0"/><geometry><cylinder radius="0.015" length="0.08"/></geometry></collision>
  </link>
</robot>
