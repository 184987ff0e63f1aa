<?xml version="1.0"?>
<robot name="twolink">
  <link name="body"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
  <joint name="hinge" type="revolute">
    <parent link="body"/><child link="lid"/><origin xyz="0 0 0.1"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1"/>
  </joint>
  <link name="lid"><visual><geometry><box size="0.1 0.1 0.02"/></geometry></visual></link>
</robot>
