<?xml version="1.0"?>
<!-- kauthpy test model: self-collision pairs. Kautham tests link pairs (i, j) with j >= i+2 whose
     parent is not i. base-a and base-b overlap (parent-child), a-b overlap (consecutive siblings),
     a-d overlap (parent-child, not consecutive): none counts. c slides (prismatic) into a: counts. -->
<robot name="chain">
  <link name="base">
    <visual><geometry><box size="0.2 0.2 0.2"/></geometry></visual>
  </link>
  <joint name="j_a" type="revolute">
    <parent link="base"/><child link="a"/>
    <origin xyz="0 0 0.15"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159"/>
  </joint>
  <link name="a">
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
  </link>
  <joint name="j_b" type="fixed">
    <parent link="base"/><child link="b"/>
    <origin xyz="0.08 0 0.12"/>
  </joint>
  <link name="b">
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
  </link>
  <joint name="j_c" type="prismatic">
    <parent link="b"/><child link="c"/>
    <origin xyz="-0.08 0.3 0.08"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.3"/>
  </joint>
  <link name="c">
    <visual><geometry><box size="0.04 0.04 0.04"/></geometry></visual>
  </link>
  <joint name="j_d" type="fixed">
    <parent link="a"/><child link="d"/>
    <origin xyz="0 0 0.08"/>
  </joint>
  <link name="d">
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
  </link>
</robot>
