<?xml version="1.0"?>
<!-- kauthpy's bartender benchmark studies (seed §4.3; problems/bar/benchmark_move.xml): the scene of bar.xml,
     a Move of the base from HOME to TABLE1-EAST, the far (east) side of customer table 1, where the straight
     motion is blocked by the table: the base controls x, y, yaw of madar_base.cntr (x = 0.5 + 5 c,
     y = 0.5 + 4 c, yaw = 2 pi c; both arms retracted).
     Planner: omplPRM with the seed's fixed parameters; the benchmark file sweeps the rest. -->
<Problem name="bar_bench_move_prm">
  <Robot robot="models/robots/madar_like.urdf" scale="1.0">
    <KauthamName name="madar"/>
    <Limits name="X" min="0.5" max="5.5"/>
    <Limits name="Y" min="0.5" max="4.5"/>
    <Limits name="Z" min="0.0" max="0.0"/>
    <Home X="2.6" Y="2.3" Z="0.0" WX="0" WY="0" WZ="1" TH="0"/>
  </Robot>

  <Obstacle obstacle="models/obstacles/bar_walls.urdf" scale="1.0">
    <KauthamName name="walls"/>
    <Home X="0" Y="0" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <!-- shelf: front edge centre at (1.5, 4.55); boards at 0.70, 1.05, 1.40 m -->
  <Obstacle obstacle="models/obstacles/shelf.urdf" scale="1.0">
    <KauthamName name="shelf"/>
    <Home X="1.5" Y="4.55" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <!-- glasses stand 3 mm above their board (a body resting exactly on a board would touch it) -->
  <Obstacle obstacle="models/obstacles/glass.urdf" scale="1.0">
    <KauthamName name="glass1"/>
    <Home X="1.34" Y="4.67" Z="1.053" WX="0" WY="0" WZ="1" TH="0"/>   <!-- SHELF_1 -->
  </Obstacle>
  <Obstacle obstacle="models/obstacles/glass.urdf" scale="1.0">
    <KauthamName name="glass2"/>
    <Home X="1.66" Y="4.67" Z="1.053" WX="0" WY="0" WZ="1" TH="0"/>   <!-- SHELF_2 -->
  </Obstacle>
  <Obstacle obstacle="models/obstacles/glass.urdf" scale="1.0">
    <KauthamName name="glass3"/>
    <Home X="1.34" Y="4.67" Z="1.403" WX="0" WY="0" WZ="1" TH="0"/>   <!-- SHELF_3 -->
  </Obstacle>
  <Obstacle obstacle="models/obstacles/glass.urdf" scale="1.0">
    <KauthamName name="glass4"/>
    <Home X="1.66" Y="4.67" Z="1.403" WX="0" WY="0" WZ="1" TH="0"/>   <!-- SHELF_4 -->
  </Obstacle>
  <Obstacle obstacle="models/obstacles/bottle.urdf" scale="1.0">
    <KauthamName name="bottle2"/>
    <Home X="1.5" Y="4.67" Z="0.703" WX="0" WY="0" WZ="1" TH="0"/>    <!-- stock, shelf board 1 -->
  </Obstacle>
  <!-- preparation table: centre (0.45, 2.5), top at 0.90 m, the robot works at its east edge x = 0.75 -->
  <Obstacle obstacle="models/obstacles/prep_table.urdf" scale="1.0">
    <KauthamName name="prep_table"/>
    <Home X="0.45" Y="2.5" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <Obstacle obstacle="models/obstacles/bottle.urdf" scale="1.0">
    <KauthamName name="bottle"/>
    <Home X="0.59" Y="2.5" Z="0.903" WX="0" WY="0" WZ="1" TH="0"/>    <!-- poured by prepare_drink -->
  </Obstacle>
  <!-- customer tables, 0.8 x 0.8 m at 0.75 m -->
  <Obstacle obstacle="models/obstacles/table.urdf" scale="1.0">
    <KauthamName name="table1"/>
    <Home X="4.2" Y="1.2" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <Obstacle obstacle="models/obstacles/table.urdf" scale="1.0">
    <KauthamName name="table2"/>
    <Home X="4.5" Y="3.7" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>

  <Controls robot="../../controls/madar_base.cntr"/>

  <Planner>
    <Parameters>
      <Name>omplPRM</Name>
      <Parameter name="_Max Planning Time">10.0</Parameter>
      <Parameter name="_Simplify Solution">0</Parameter>
      <Parameter name="BounceDistanceThreshold">5</Parameter>
      <Parameter name="BounceSteps">10</Parameter>
      <Parameter name="MaxNearestNeighbors">5</Parameter>
      <Parameter name="MinExpandTime">5</Parameter>
      <Parameter name="MinGrowTime">5</Parameter>
      <Parameter name="DistanceThreshold">50</Parameter>
      <Parameter name="Sampler 0(r) 1(h) 2(sdk) 3(g)">0</Parameter>
    </Parameters>
    <Queries>
      <Query>
        <!-- HOME (2.6, 2.3, yaw 0) to TABLE1-EAST (5.06, 1.2, yaw pi): facing table1 from the east, the base's
             front 0.16 m from its edge at x 4.6 (TABLE1 serves it from the west, 0.14 m) -->
        <Init>0.42 0.45 0</Init>
        <Goal>0.912 0.175 0.5</Goal>
      </Query>
    </Queries>
  </Planner>
</Problem>
