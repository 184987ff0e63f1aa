<?xml version="1.0"?>
<!-- kauthpy test fixture (our own): a crate 0.08 x 0.2 x 0.15 m; frame at the centre of its bottom face. -->
<robot name="crate">
  <link name="crate">
    <visual><origin xyz="0 0 0.075"/><geometry><box size="0.08 0.2 0.15"/></geometry></visual>
    <collision><origin xyz="0 0 0.075"/><geometry><box size="0.08 0.2 0.15"/></geometry></collision>
  </link>
</robot>
