<?xml version="1.0"?>
<!-- kauthpy test fixture (our own): a solid 0.4 x 0.6 m cabinet, 0.6 m high; frame at the centre of its footprint. -->
<robot name="cabinet">
  <link name="cabinet">
    <visual><origin xyz="0 0 0.3"/><geometry><box size="0.4 0.6 0.6"/></geometry></visual>
    <collision><origin xyz="0 0 0.3"/><geometry><box size="0.4 0.6 0.6"/></geometry></collision>
  </link>
</robot>
