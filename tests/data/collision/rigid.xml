<?xml version="1.0"?>
<Problem name="rigidly overlapping links">
  <Robot robot="rigid.urdf" scale="1.0">
    <Home X="0" Y="0" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Robot>
  <Controls robot="rigid.cntr"/>
  <Planner>
    <Parameters><Name>omplRRTConnect</Name></Parameters>
    <Queries><Query><Init>0.5</Init><Goal>0.6</Goal></Query></Queries>
  </Planner>
</Problem>
