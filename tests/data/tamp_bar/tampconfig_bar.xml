<?xml version="1.0"?>
<!-- kauthpy test fixture (our own): a tiny bar with a shelf, in the bartender seed's tampconfig dialect.
     The directory is written the way Kautham writes it: a leading slash is relative to the tree that
     holds it (here the repository), found by walking up from this file. -->
<Config>
  <Problemfiles>
    <pddldomain name="bar_domain.pddl"/>
    <pddlproblem name="bar_problem.pddl"/>
    <kautham name="bar_kautham.xml"/>
    <directory name="/tests/data/tamp_bar/"/>
    <graspit name="DUMMY NO GRASPIT TO BE USED HERE"/>
  </Problemfiles>
  <States>
    <!-- Initial state with the robot at HOME -->
    <Initial>
      <Object name="GLASS1" kthname="glass1">0.60 1.10 0.735 0 0 1 0</Object> <!-- axis-angle -->
      <Robot name="MADAR" controlfile="controls/bar_base.cntr"> 0.5 0.5 0.5 </Robot>
    </Initial>
  </States>
  <Actions>
    <Move robot="MADAR" region_from="HOME" region_to="SHELF">
      <Rob> 0 </Rob>
      <Cont> controls/bar_base.cntr </Cont>
      <InitControls> 0.5 0.5 0.5 </InitControls>
      <GoalControls> 0.75 0.75 0.25 </GoalControls>
    </Move>
    <Move robot="MADAR" region_from="SHELF" region_to="TABLE1">
      <Rob>0</Rob>
      <Cont>controls/bar_base.cntr</Cont>
      <InitControls>0.75 0.75 0.25</InitControls>
      <GoalControls>0.30 0.20 0.50</GoalControls>
    </Move>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>7</Link>
      <Cont>controls/bar_arm.cntr</Cont>
      <!-- Base X, Y, yaw fixed by the control file; 6 arm joints -->
      <InitControls>0.45 0.58 0.13 0.5 0.5 0.7</InitControls>
      <GoalControls>0.24 0.395 0.274 0.620 0.774 0.632</GoalControls>
      <Graspcontrols>0.24 0.395 0.274 0.620 0.774 0.632</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="TABLE1_LEFT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Cont>controls/bar_arm.cntr</Cont>
      <InitControls>0.45 0.58 0.13 0.5 0.5 0.7</InitControls>
      <GoalControls>0.30 0.41 0.30 0.61 0.70 0.60</GoalControls>
      <Pose>0.30 0.20 0.735 0 0 1 0</Pose>
    </Place>
    <Prepare_drink robot="MADAR" glass="GLASS1" section="PREP_SECTION1">
      <Rob>0</Rob>
      <Obj>bottle</Obj>
      <Link>7</Link>
      <ArmCont>controls/bar_arm.cntr</ArmCont>
      <HandCont>controls/bar_hand.cntr</HandCont>
      <InitControls>0.45 0.58 0.13 0.5 0.5 0.7</InitControls>
      <GoalControls>0.293 0.451 0.447 0.534 0.65 0.628</GoalControls>
      <GlassPosition>0.229 0.391 0.447 0.5 0.737 0.861</GlassPosition>
    </Prepare_drink>
  </Actions>
</Config>
