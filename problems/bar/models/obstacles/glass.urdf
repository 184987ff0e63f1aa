<?xml version="1.0"?>
<!-- A drinking glass: a cylinder 0.07 m in diameter and 0.12 m high. Frame: centre of the bottom face
     (so an object pose is the point it stands on); the grasp point is 0.06 m above it.
     Used four times in problems/bar/bar.xml, each with its own KauthamName (glass1 .. glass4). -->
<robot name="glass">
  <link name="glass">
    <visual><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.12"/></geometry>
      <material name="glass_color1"><color rgba="0.75 0.90 1.0 0.6"/></material></visual>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.12"/></geometry></collision>
  </link>
</robot>
