<?xml version="1.0"?>
<!-- kauthpy example: turn a bar through a doorway from one room to the other. -->
<Problem name="bar_doorway">
  <Robot robot="models/robots/bar.urdf" scale="1.0">
    <Limits name="X" min="0.0" max="4.0"/>
    <Limits name="Y" min="0.0" max="2.0"/>
    <Limits name="Z" min="0.25" max="0.25"/>
    <Home X="0.0" Y="0.0" Z="0.25" WX="0" WY="0" WZ="1" TH="0"/>
  </Robot>
  <Obstacle obstacle="models/obstacles/two_rooms.urdf" scale="1.0">
    <Home X="0" Y="0" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <Controls robot="../controls/bar_planar.cntr"/>
  <Planner>
    <Parameters>
      <Name>omplRRTConnect</Name>
      <Parameter name="_Max Planning Time">5.0</Parameter>
      <Parameter name="_Simplify Solution">2</Parameter>
      <Parameter name="Range">0.1</Parameter>
    </Parameters>
    <Queries>
      <Query>
        <Init>0.2 0.5 0.25</Init>
        <Goal>0.8 0.5 0.25</Goal>
      </Query>
    </Queries>
  </Planner>
</Problem>
