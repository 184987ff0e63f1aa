<?xml version="1.0"?>
<!-- kauthpy test fixture (our own): a planar picker in a 6 x 4 m room with two shelf cabinets (SHELF_A at
     x 3.5-3.9, y 0.3-0.9 holding section S1; SHELF_B at y 2.5-3.1 holding S2) and a table (x 0.3-0.7,
     y 0.3-0.9, section T1). A crate on SHELF_A stands between the robot and S1, so the arm cannot reach it.
     Base controls: x = 6 c, y = 4 c, yaw = 2 pi c (controls/base.cntr). -->
<Problem name="tamp_block">
  <Robot robot="models/picker.urdf" scale="1.0">
    <KauthamName name="picker"/>
    <Limits name="X" min="0.0" max="6.0"/>
    <Limits name="Y" min="0.0" max="4.0"/>
    <Limits name="Z" min="0.0" max="0.0"/>
    <Home X="0" Y="0" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Robot>
  <Obstacle obstacle="models/cabinet.urdf" scale="1.0">
    <KauthamName name="shelf_a"/>
    <Home X="3.7" Y="0.6" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <Obstacle obstacle="models/cabinet.urdf" scale="1.0">
    <KauthamName name="shelf_b"/>
    <Home X="3.7" Y="2.8" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <Obstacle obstacle="models/cabinet.urdf" scale="1.0">
    <KauthamName name="table"/>
    <Home X="0.5" Y="0.6" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <Obstacle obstacle="models/crate.urdf" scale="1.0">
    <KauthamName name="crate"/>
    <Home X="3.56" Y="0.6" Z="0.6" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <Obstacle obstacle="models/block.urdf" scale="1.0">
    <KauthamName name="block1"/>
    <Home X="3.7" Y="0.6" Z="0.633" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <Obstacle obstacle="models/block.urdf" scale="1.0">
    <KauthamName name="block2"/>
    <Home X="3.7" Y="2.8" Z="0.633" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <Controls robot="controls/base.cntr"/>
  <Planner>
    <Parameters>
      <Name>omplRRTConnect</Name>
      <Parameter name="_Max Planning Time">5.0</Parameter>
      <Parameter name="_Simplify Solution">2</Parameter>
      <Parameter name="Range">0.5</Parameter>
    </Parameters>
    <Queries>
      <Query>
        <Init>0.2 0.5 0</Init>
        <Goal>0.5 0.15 0</Goal>
      </Query>
    </Queries>
  </Planner>
</Problem>
