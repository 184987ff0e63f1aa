<?xml version="1.0"?>
<!-- kauthpy test problem: block sits 35 mm past the beam's tip; wall is where the block goes when the
     beam turns +90 degrees (out of the beam's reach); stub is where the beam goes at 180 degrees;
     ghost overlaps the beam at 0 degrees but has collision disabled; twolink has two links. -->
<Problem name="attach and detach">
  <Robot robot="arm.urdf" scale="1.0">
    <Home X="0" Y="0" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Robot>
  <Obstacle obstacle="block.urdf" scale="1.0">
    <Home X="0.56" Y="0" Z="0.1" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <Obstacle obstacle="wall.urdf" scale="1.0">
    <Home X="0" Y="0.56" Z="0.1" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <Obstacle obstacle="stub.urdf" scale="1.0">
    <Home X="-0.3" Y="0" Z="0.1" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <Obstacle obstacle="ghost.urdf" scale="1.0">
    <Home X="0.25" Y="0" Z="0.1" WX="0" WY="0" WZ="1" TH="0"/>
    <Collision enabled="false"/>
  </Obstacle>
  <Obstacle obstacle="twolink.urdf" scale="1.0">
    <Home X="2" Y="0" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <Controls robot="arm.cntr"/>
  <Planner>
    <Parameters><Name>omplRRTConnect</Name></Parameters>
    <Queries><Query><Init>0.5</Init><Goal>0.75</Goal></Query></Queries>
  </Planner>
</Problem>
