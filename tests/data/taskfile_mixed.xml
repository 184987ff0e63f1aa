<?xml version="1.0"?>
<!-- hand-written fixture: every block kind, Kautham-tolerated whitespace -->
<Task name="mixed &amp; &quot;odd&quot; name">
  <Initialstate>
    <Object object="can">1 2 3	0 0 1 1.5707963267948966</Object>
    <Object object="tray"> -0.5 0.25 0.78 1.0 0.0 0.0 0.0 </Object>
  </Initialstate>
  <Transit control_file="controls/ignored.cntr">
    <Conf>0.1 0.2 0.3</Conf>
    <Conf>
      4e-1	+.5
      -6.E0
    </Conf>
  </Transit>
  <Transfer object="can" robot="0" link="14">
    <Conf>1 2 3</Conf>
  </Transfer>
  <MultiTransfer numobjects="2" object1="can" object2="tray" robot=" 1 " link="3">
    <Conf>7 8 9</Conf>
    <Conf>10 11 12</Conf>
  </MultiTransfer>
  <Transit/>
</Task>
