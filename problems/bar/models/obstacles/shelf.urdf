<?xml version="1.0"?>
<!-- The bar shelf: 1.2 m wide, 0.36 m deep, 1.8 m high, open at the front.
     Frame: floor level, centre of the front edge; the shelf extends along +y (away from the robot),
     the front faces -y. Three boards, top surfaces at z = 0.70 (board 1), 1.05 (board 2), 1.40 (board 3),
     each 0.025 thick and 0.34 deep, between two side panels; back panel, top cap and plinth.
     Sections (places of the PDDL problem; objects stand 0.12 m behind the front edge):
       SHELF_1 board 2, x = -0.16    SHELF_2 board 2, x = +0.16
       SHELF_3 board 3, x = -0.16    SHELF_4 board 3, x = +0.16      (board 1 holds the stock bottle) -->
<robot name="shelf">
  <link name="shelf">
    <visual><origin xyz="-0.5875 0.18 0.9" rpy="0 0 0"/><geometry><box size="0.025 0.36 1.8"/></geometry>
      <material name="shelf_color1"><color rgba="0.55 0.35 0.20 1"/></material></visual>
    <visual><origin xyz="0.5875 0.18 0.9" rpy="0 0 0"/><geometry><box size="0.025 0.36 1.8"/></geometry>
      <material name="shelf_color1"><color rgba="0.55 0.35 0.20 1"/></material></visual>
    <visual><origin xyz="0 0.35 0.9" rpy="0 0 0"/><geometry><box size="1.15 0.02 1.8"/></geometry>
      <material name="shelf_color2"><color rgba="0.45 0.28 0.15 1"/></material></visual>
    <visual><origin xyz="0 0.18 1.7875" rpy="0 0 0"/><geometry><box size="1.15 0.36 0.025"/></geometry>
      <material name="shelf_color1"><color rgba="0.55 0.35 0.20 1"/></material></visual>
    <visual><origin xyz="0 0.18 0.05" rpy="0 0 0"/><geometry><box size="1.15 0.36 0.1"/></geometry>
      <material name="shelf_color2"><color rgba="0.45 0.28 0.15 1"/></material></visual>
    <visual><origin xyz="0 0.17 0.6875" rpy="0 0 0"/><geometry><box size="1.15 0.34 0.025"/></geometry>
      <material name="shelf_color3"><color rgba="0.65 0.45 0.25 1"/></material></visual>
    <visual><origin xyz="0 0.17 1.0375" rpy="0 0 0"/><geometry><box size="1.15 0.34 0.025"/></geometry>
      <material name="shelf_color3"><color rgba="0.65 0.45 0.25 1"/></material></visual>
    <visual><origin xyz="0 0.17 1.3875" rpy="0 0 0"/><geometry><box size="1.15 0.34 0.025"/></geometry>
      <material name="shelf_color3"><color rgba="0.65 0.45 0.25 1"/></material></visual>
    <collision><origin xyz="-0.5875 0.18 0.9" rpy="0 0 0"/><geometry><box size="0.025 0.36 1.8"/></geometry></collision>
    <collision><origin xyz="0.5875 0.18 0.9" rpy="0 0 0"/><geometry><box size="0.025 0.36 1.8"/></geometry></collision>
    <collision><origin xyz="0 0.35 0.9" rpy="0 0 0"/><geometry><box size="1.15 0.02 1.8"/></geometry></collision>
    <collision><origin xyz="0 0.18 1.7875" rpy="0 0 0"/><geometry><box size="1.15 0.36 0.025"/></geometry></collision>
    <collision><origin xyz="0 0.18 0.05" rpy="0 0 0"/><geometry><box size="1.15 0.36 0.1"/></geometry></collision>
    <collision><origin xyz="0 0.17 0.6875" rpy="0 0 0"/><geometry><box size="1.15 0.34 0.025"/></geometry></collision>
    <collision><origin xyz="0 0.17 1.0375" rpy="0 0 0"/><geometry><box size="1.15 0.34 0.025"/></geometry></collision>
    <collision><origin xyz="0 0.17 1.3875" rpy="0 0 0"/><geometry><box size="1.15 0.34 0.025"/></geometry></collision>
  </link>
</robot>
