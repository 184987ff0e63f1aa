<?xml version="1.0"?>
<robot name="wall">
  <link name="body">
    <visual><geometry><box size="0.1 0.02 0.2"/></geometry></visual>
  </link>
</robot>
