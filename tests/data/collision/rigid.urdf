<?xml version="1.0"?>
<!-- kauthpy test model: links base and z are joined by fixed joints only (z hangs from x) and overlap,
     and they are not consecutive: Kautham tests the pair, so every configuration is in collision. -->
<robot name="rigid">
  <link name="base"><visual><geometry><box size="0.2 0.2 0.2"/></geometry></visual></link>
  <joint name="j_x" type="fixed">
    <parent link="base"/><child link="x"/><origin xyz="0 0 0.3"/>
  </joint>
  <link name="x"><visual><geometry><box size="0.05 0.05 0.05"/></geometry></visual></link>
  <joint name="j_y" type="revolute">
    <parent link="base"/><child link="y"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1"/>
  </joint>
  <link name="y"><visual><geometry><box size="0.05 0.05 0.05"/></geometry></visual></link>
  <joint name="j_z" type="fixed">
    <parent link="x"/><child link="z"/><origin xyz="0 0 -0.25"/>
  </joint>
  <link name="z"><visual><geometry><box size="0.05 0.05 0.05"/></geometry></visual></link>
</robot>
