<?xml version="1.0"?>
<!-- kauthpy test fixture (our own): a planar mobile picker. Kautham links: 0 base, 1 lift (prismatic z),
     2 reach (prismatic x, the arm; its tip is 0.2 m ahead of the joint, and it holds a block 0.05 m
     ahead of its tip), 3 latch (prismatic z, the "hand", cosmetic). Arm retracted: lift 0, reach 0. -->
<robot name="picker">
  <link name="base">
    <visual><origin xyz="0 0 0.15"/><geometry><box size="0.4 0.4 0.3"/></geometry></visual>
    <collision><origin xyz="0 0 0.15"/><geometry><box size="0.4 0.4 0.3"/></geometry></collision>
  </link>
  <link name="lift">
    <visual><origin xyz="0 0 0.05"/><geometry><box size="0.06 0.06 0.1"/></geometry></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.06 0.06 0.1"/></geometry></collision>
  </link>
  <link name="reach">
    <visual><origin xyz="0.05 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></visual>
    <collision><origin xyz="0.05 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></collision>
  </link>
  <link name="latch">
    <visual><origin xyz="0.0075 0 0.035"/><geometry><box size="0.015 0.04 0.02"/></geometry></visual>
    <collision><origin xyz="0.0075 0 0.035"/><geometry><box size="0.015 0.04 0.02"/></geometry></collision>
  </link>
  <joint name="lift_joint" type="prismatic">
    <parent link="base"/><child link="lift"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="reach_joint" type="prismatic">
    <parent link="lift"/><child link="reach"/><origin xyz="0 0 0.1"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="latch_joint" type="prismatic">
    <parent link="reach"/><child link="latch"/><origin xyz="0.2 0 0"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.02" effort="1" velocity="1"/>
  </joint>
</robot>
