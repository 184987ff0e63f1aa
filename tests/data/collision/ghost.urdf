<?xml version="1.0"?>
<robot name="ghost">
  <link name="body">
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
  </link>
</robot>
