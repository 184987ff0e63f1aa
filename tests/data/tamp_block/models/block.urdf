<?xml version="1.0"?>
<!-- kauthpy test fixture (our own): a 6 cm cube; frame at its centre. -->
<robot name="block">
  <link name="block">
    <visual><geometry><box size="0.06 0.06 0.06"/></geometry></visual>
    <collision><geometry><box size="0.06 0.06 0.06"/></geometry></collision>
  </link>
</robot>
