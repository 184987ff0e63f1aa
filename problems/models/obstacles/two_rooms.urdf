<?xml version="1.0"?>
<!-- kauthpy example: two 2 m x 2 m rooms joined by a 0.5 m doorway (our own model). -->
<robot name="two_rooms">
  <link name="base">
    <visual><origin xyz="2.0 -0.1 0.25"/><geometry><box size="4.4 0.2 0.5"/></geometry></visual>
    <visual><origin xyz="2.0 2.1 0.25"/><geometry><box size="4.4 0.2 0.5"/></geometry></visual>
    <visual><origin xyz="-0.1 1.0 0.25"/><geometry><box size="0.2 2.0 0.5"/></geometry></visual>
    <visual><origin xyz="4.1 1.0 0.25"/><geometry><box size="0.2 2.0 0.5"/></geometry></visual>
    <visual><origin xyz="2.0 0.375 0.25"/><geometry><box size="0.2 0.75 0.5"/></geometry></visual>
    <visual><origin xyz="2.0 1.625 0.25"/><geometry><box size="0.2 0.75 0.5"/></geometry></visual>
    <collision><origin xyz="2.0 -0.1 0.25"/><geometry><box size="4.4 0.2 0.5"/></geometry></collision>
    <collision><origin xyz="2.0 2.1 0.25"/><geometry><box size="4.4 0.2 0.5"/></geometry></collision>
    <collision><origin xyz="-0.1 1.0 0.25"/><geometry><box size="0.2 2.0 0.5"/></geometry></collision>
    <collision><origin xyz="4.1 1.0 0.25"/><geometry><box size="0.2 2.0 0.5"/></geometry></collision>
    <collision><origin xyz="2.0 0.375 0.25"/><geometry><box size="0.2 0.75 0.5"/></geometry></collision>
    <collision><origin xyz="2.0 1.625 0.25"/><geometry><box size="0.2 0.75 0.5"/></geometry></collision>
  </link>
</robot>
