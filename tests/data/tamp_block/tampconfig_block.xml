<?xml version="1.0"?>
<!-- kauthpy test fixture (our own), in the bartender seed's dialect: fetch a block and serve it on the table.
     The crate on SHELF_A blocks section S1, so the first plan (via S1) fails at approach_section and the
     pipeline has to forbid it and replan through SHELF_B / S2. Arm controls: lift reach latch (latch 1 open). -->
<Config>
  <Problemfiles>
    <pddldomain name="block_domain.pddl"/>
    <pddlproblem name="block_problem.pddl"/>
    <kautham name="block.xml"/>
    <directory name=""/>
  </Problemfiles>
  <States>
    <Initial>
      <Object name="BLOCK1" kthname="block1">3.7 0.6 0.633 0 0 1 0</Object>
      <Object name="BLOCK2" kthname="block2">3.7 2.8 0.633 0 0 1 0</Object>
      <Robot name="PICKER" controlfile="controls/base.cntr">0.2 0.5 0</Robot>
    </Initial>
  </States>
  <Actions>
    <Move robot="PICKER" region_from="HOME" region_to="SHELF_A">
      <Rob>0</Rob>
      <Cont>controls/base.cntr</Cont>
      <InitControls>0.2 0.5 0</InitControls>
      <GoalControls>0.5 0.15 0</GoalControls>
    </Move>
    <Move robot="PICKER" region_from="SHELF_A" region_to="SHELF_B">
      <Rob>0</Rob>
      <Cont>controls/base.cntr</Cont>
      <InitControls>0.5 0.15 0</InitControls>
      <GoalControls>0.5 0.7 0</GoalControls>
    </Move>
    <Move robot="PICKER" region_from="SHELF_A" region_to="TABLE">
      <Rob>0</Rob>
      <Cont>controls/base.cntr</Cont>
      <InitControls>0.5 0.15 0</InitControls>
      <GoalControls>0.2 0.15 0.5</GoalControls>
    </Move>
    <Move robot="PICKER" region_from="SHELF_B" region_to="TABLE">
      <Rob>0</Rob>
      <Cont>controls/base.cntr</Cont>
      <InitControls>0.5 0.7 0</InitControls>
      <GoalControls>0.2 0.15 0.5</GoalControls>
    </Move>
    <Approach_section robot="PICKER" location="SHELF_A" section="S1">
      <Rob>0</Rob>
      <Cont>controls/arm_A.cntr</Cont>
      <InitControls>0 0 1</InitControls>
      <GoalControls>0.466 0.9 1</GoalControls>
    </Approach_section>
    <Retractarm robot="PICKER" location="SHELF_A" section="S1">
      <Rob>0</Rob>
      <Cont>controls/arm_A.cntr</Cont>
      <GoalControls>0 0 1</GoalControls>
    </Retractarm>
    <Approach_section robot="PICKER" location="SHELF_B" section="S2">
      <Rob>0</Rob>
      <Cont>controls/arm_B.cntr</Cont>
      <InitControls>0 0 1</InitControls>
      <GoalControls>0.466 0.9 1</GoalControls>
    </Approach_section>
    <Retractarm robot="PICKER" location="SHELF_B" section="S2">
      <Rob>0</Rob>
      <Cont>controls/arm_B.cntr</Cont>
      <GoalControls>0 0 1</GoalControls>
    </Retractarm>
    <Approach_section robot="PICKER" location="TABLE" section="T1">
      <Rob>0</Rob>
      <Cont>controls/arm_T.cntr</Cont>
      <InitControls>0 0 1</InitControls>
      <GoalControls>0.466 0.9 0</GoalControls>
    </Approach_section>
    <Retractarm robot="PICKER" location="TABLE" section="T1">
      <Rob>0</Rob>
      <Cont>controls/arm_T.cntr</Cont>
      <GoalControls>0 0 1</GoalControls>
    </Retractarm>
    <Pick robot="PICKER" block="BLOCK1" section="S1">
      <Rob>0</Rob>
      <Obj>block1</Obj>
      <Link>2</Link>
      <Cont>controls/arm_A.cntr</Cont>
      <Graspcontrols>0.466 0.9 0</Graspcontrols>
    </Pick>
    <Pick robot="PICKER" block="BLOCK2" section="S2">
      <Rob>0</Rob>
      <Obj>block2</Obj>
      <Link>2</Link>
      <Cont>controls/arm_B.cntr</Cont>
      <Graspcontrols>0.466 0.9 0</Graspcontrols>
    </Pick>
    <Place robot="PICKER" block="BLOCK1" section="T1">
      <Rob>0</Rob>
      <Obj>block1</Obj>
      <Cont>controls/arm_T.cntr</Cont>
      <Graspcontrols>0.466 0.9 1</Graspcontrols>
    </Place>
    <Place robot="PICKER" block="BLOCK2" section="T1">
      <Rob>0</Rob>
      <Obj>block2</Obj>
      <Cont>controls/arm_T.cntr</Cont>
      <Graspcontrols>0.466 0.9 1</Graspcontrols>
    </Place>
  </Actions>
</Config>
