<?xml version="1.0"?>
<robot name="block">
  <link name="body">
    <visual><geometry><box size="0.05 0.05 0.05"/></geometry></visual>
  </link>
</robot>
