<?xml version="1.0"?>
<!-- kauthpy's robotic bartender (problems/bar/): one filled glass to a customer table (glass1 from SHELF_1 to TABLE2-LEFT).
     The seed's dialect: one entry per grounded PDDL action a plan can use, the attributes in the
     action's parameter order. Written by problems/bar/tools/compute_controls.py (write mode), which
     also checks every control vector below (problems/bar/README.md has the layout and the numbers).
     Control files are found beside the Kautham problem (problems/bar/), so they are written
     ../../controls/... like the problem's own <Controls>. -->
<Config>
  <Problemfiles>
    <pddldomain name="pddl/robot_bartender.pddl"/>
    <pddlproblem name="pddl/deliver_drink.pddl"/>
    <kautham name="bar.xml"/>
    <directory name="/problems/bar/"/>   <!-- leading "/": that folder of the repository tree -->
    <graspit name=""/>
  </Problemfiles>
  <States>
    <Initial>
      <!-- x y z of the object's base point, then axis-angle (ax ay az angle), as in <Home> -->
      <Object name="GLASS1" kthname="glass1">1.34 4.67 1.053 0 0 1 0</Object>   <!-- SHELF_1 -->
      <Object name="GLASS2" kthname="glass2">1.66 4.67 1.053 0 0 1 0</Object>   <!-- SHELF_2 -->
      <Object name="GLASS3" kthname="glass3">1.34 4.67 1.403 0 0 1 0</Object>   <!-- SHELF_3 -->
      <Object name="GLASS4" kthname="glass4">1.66 4.67 1.403 0 0 1 0</Object>   <!-- SHELF_4 -->
      <Object name="BOTTLE" kthname="bottle">0.59 2.5 0.903 0 0 1 0</Object>   <!-- on the preparation table -->
      <Object name="BOTTLE2" kthname="bottle2">1.5 4.67 0.703 0 0 1 0</Object>   <!-- stock, shelf board 1 -->
      <Robot name="MADAR" controlfile="../../controls/madar_base.cntr">0.42 0.45 0</Robot>   <!-- at HOME, arms retracted -->
    </Initial>
  </States>
  <Actions>
    <!-- Move: base controls x y yaw of madar_base.cntr (arms retracted); one entry per pair of
         locations, the reverse move is the same entry with Init and Goal swapped -->
    <Move robot="MADAR" region_from="HOME" region_to="SHELF">
      <Rob>0</Rob>
      <Cont>../../controls/madar_base.cntr</Cont>
      <InitControls>0.42 0.45 0</InitControls>
      <GoalControls>0.2 0.8925 0.25</GoalControls>
    </Move>
    <Move robot="MADAR" region_from="HOME" region_to="PREPARATION-TABLE">
      <Rob>0</Rob>
      <Cont>../../controls/madar_base.cntr</Cont>
      <InitControls>0.42 0.45 0</InitControls>
      <GoalControls>0.138 0.5 0.5</GoalControls>
    </Move>
    <Move robot="MADAR" region_from="HOME" region_to="TABLE1">
      <Rob>0</Rob>
      <Cont>../../controls/madar_base.cntr</Cont>
      <InitControls>0.42 0.45 0</InitControls>
      <GoalControls>0.572 0.175 0</GoalControls>
    </Move>
    <Move robot="MADAR" region_from="HOME" region_to="TABLE2">
      <Rob>0</Rob>
      <Cont>../../controls/madar_base.cntr</Cont>
      <InitControls>0.42 0.45 0</InitControls>
      <GoalControls>0.8 0.59 0.25</GoalControls>
    </Move>
    <Move robot="MADAR" region_from="SHELF" region_to="PREPARATION-TABLE">
      <Rob>0</Rob>
      <Cont>../../controls/madar_base.cntr</Cont>
      <InitControls>0.2 0.8925 0.25</InitControls>
      <GoalControls>0.138 0.5 0.5</GoalControls>
    </Move>
    <Move robot="MADAR" region_from="SHELF" region_to="TABLE1">
      <Rob>0</Rob>
      <Cont>../../controls/madar_base.cntr</Cont>
      <InitControls>0.2 0.8925 0.25</InitControls>
      <GoalControls>0.572 0.175 0</GoalControls>
    </Move>
    <Move robot="MADAR" region_from="SHELF" region_to="TABLE2">
      <Rob>0</Rob>
      <Cont>../../controls/madar_base.cntr</Cont>
      <InitControls>0.2 0.8925 0.25</InitControls>
      <GoalControls>0.8 0.59 0.25</GoalControls>
    </Move>
    <Move robot="MADAR" region_from="PREPARATION-TABLE" region_to="TABLE1">
      <Rob>0</Rob>
      <Cont>../../controls/madar_base.cntr</Cont>
      <InitControls>0.138 0.5 0.5</InitControls>
      <GoalControls>0.572 0.175 0</GoalControls>
    </Move>
    <Move robot="MADAR" region_from="PREPARATION-TABLE" region_to="TABLE2">
      <Rob>0</Rob>
      <Cont>../../controls/madar_base.cntr</Cont>
      <InitControls>0.138 0.5 0.5</InitControls>
      <GoalControls>0.8 0.59 0.25</GoalControls>
    </Move>
    <Move robot="MADAR" region_from="TABLE1" region_to="TABLE2">
      <Rob>0</Rob>
      <Cont>../../controls/madar_base.cntr</Cont>
      <InitControls>0.572 0.175 0</InitControls>
      <GoalControls>0.8 0.59 0.25</GoalControls>
    </Move>
    <!-- ===================== SHELF: sections SHELF_1, SHELF_2, SHELF_3, SHELF_4 -->
    <!-- Approach_section / Retractarm: the six arm joints of madar_<hand>_arm_shelf.cntr (base pinned there); retracted pose <-> the gripper (open) around the section's object -->
    <Approach_section robot="MADAR" hand="LEFT-HAND" location="SHELF" section="SHELF_1">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_shelf.cntr</Cont>
      <InitControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</InitControls>
      <GoalControls>0.480437 0.547995 0.832833 0.619172 0.82593 0.75</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="LEFT-HAND" location="SHELF" section="SHELF_1">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_shelf.cntr</Cont>
      <InitControls>0.480437 0.547995 0.832833 0.619172 0.82593 0.75</InitControls>
      <GoalControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="RIGHT-HAND" location="SHELF" section="SHELF_1">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_shelf.cntr</Cont>
      <InitControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</InitControls>
      <GoalControls>0.627543 0.430478 0.200583 0.368939 0.28205 0.25</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="RIGHT-HAND" location="SHELF" section="SHELF_1">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_shelf.cntr</Cont>
      <InitControls>0.627543 0.430478 0.200583 0.368939 0.28205 0.25</InitControls>
      <GoalControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="LEFT-HAND" location="SHELF" section="SHELF_2">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_shelf.cntr</Cont>
      <InitControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</InitControls>
      <GoalControls>0.372457 0.569522 0.799417 0.631061 0.71795 0.75</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="LEFT-HAND" location="SHELF" section="SHELF_2">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_shelf.cntr</Cont>
      <InitControls>0.372457 0.569522 0.799417 0.631061 0.71795 0.75</InitControls>
      <GoalControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="RIGHT-HAND" location="SHELF" section="SHELF_2">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_shelf.cntr</Cont>
      <InitControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</InitControls>
      <GoalControls>0.519563 0.452005 0.167167 0.380828 0.17407 0.25</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="RIGHT-HAND" location="SHELF" section="SHELF_2">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_shelf.cntr</Cont>
      <InitControls>0.519563 0.452005 0.167167 0.380828 0.17407 0.25</InitControls>
      <GoalControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="LEFT-HAND" location="SHELF" section="SHELF_3">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_shelf.cntr</Cont>
      <InitControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</InitControls>
      <GoalControls>0.480437 0.501282 0.73103 0.767688 0.82593 0.75</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="LEFT-HAND" location="SHELF" section="SHELF_3">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_shelf.cntr</Cont>
      <InitControls>0.480437 0.501282 0.73103 0.767688 0.82593 0.75</InitControls>
      <GoalControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="RIGHT-HAND" location="SHELF" section="SHELF_3">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_shelf.cntr</Cont>
      <InitControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</InitControls>
      <GoalControls>0.627543 0.470404 0.300274 0.229323 0.28205 0.25</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="RIGHT-HAND" location="SHELF" section="SHELF_3">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_shelf.cntr</Cont>
      <InitControls>0.627543 0.470404 0.300274 0.229323 0.28205 0.25</InitControls>
      <GoalControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="LEFT-HAND" location="SHELF" section="SHELF_4">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_shelf.cntr</Cont>
      <InitControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</InitControls>
      <GoalControls>0.372457 0.529596 0.699726 0.770677 0.71795 0.75</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="LEFT-HAND" location="SHELF" section="SHELF_4">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_shelf.cntr</Cont>
      <InitControls>0.372457 0.529596 0.699726 0.770677 0.71795 0.75</InitControls>
      <GoalControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="RIGHT-HAND" location="SHELF" section="SHELF_4">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_shelf.cntr</Cont>
      <InitControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</InitControls>
      <GoalControls>0.519563 0.498718 0.26897 0.232312 0.17407 0.25</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="RIGHT-HAND" location="SHELF" section="SHELF_4">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_shelf.cntr</Cont>
      <InitControls>0.519563 0.498718 0.26897 0.232312 0.17407 0.25</InitControls>
      <GoalControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</GoalControls>
    </Retractarm>
    <!-- Pick / Place: the gripper control of madar_<hand>_hand_<section>.cntr (base and arm pinned at the section): 1 open <-> 0 closed on the glass; <Graspcontrols> is the closed (grasp) vector; attach <Obj> to <Link> (12 left_tool_link, 23 right_tool_link) -->
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="SHELF_1">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="SHELF_2">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_3.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_3.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_3.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_3.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_3.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_3.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_3.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_3.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_3.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_3.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_3.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_3.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_3.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_3.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_3.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="SHELF_3">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_3.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_4.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_4.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_4.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_4.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_4.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_4.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_4.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_shelf_4.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_4.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_4.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_4.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_4.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_4.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_4.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_4.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="SHELF_4">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_shelf_4.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <!-- ===================== PREPARATION-TABLE: sections PREP-SECTION1, PREP-SECTION2 -->
    <!-- Approach_section / Retractarm: the six arm joints of madar_<hand>_arm_prep.cntr (base pinned there); retracted pose <-> the gripper (open) around the section's object -->
    <Approach_section robot="MADAR" hand="LEFT-HAND" location="PREPARATION-TABLE" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_prep.cntr</Cont>
      <InitControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</InitControls>
      <GoalControls>0.491671 0.602511 0.845311 0.552179 0.805333 0.75</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="LEFT-HAND" location="PREPARATION-TABLE" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_prep.cntr</Cont>
      <InitControls>0.491671 0.602511 0.845311 0.552179 0.805333 0.75</InitControls>
      <GoalControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="RIGHT-HAND" location="PREPARATION-TABLE" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_prep.cntr</Cont>
      <InitControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</InitControls>
      <GoalControls>0.640639 0.376222 0.211372 0.412406 0.295146 0.25</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="RIGHT-HAND" location="PREPARATION-TABLE" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_prep.cntr</Cont>
      <InitControls>0.640639 0.376222 0.211372 0.412406 0.295146 0.25</InitControls>
      <GoalControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="LEFT-HAND" location="PREPARATION-TABLE" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_prep.cntr</Cont>
      <InitControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</InitControls>
      <GoalControls>0.359361 0.623778 0.788628 0.587594 0.704854 0.75</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="LEFT-HAND" location="PREPARATION-TABLE" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_prep.cntr</Cont>
      <InitControls>0.359361 0.623778 0.788628 0.587594 0.704854 0.75</InitControls>
      <GoalControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="RIGHT-HAND" location="PREPARATION-TABLE" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_prep.cntr</Cont>
      <InitControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</InitControls>
      <GoalControls>0.508329 0.397489 0.154689 0.447821 0.194667 0.25</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="RIGHT-HAND" location="PREPARATION-TABLE" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_prep.cntr</Cont>
      <InitControls>0.508329 0.397489 0.154689 0.447821 0.194667 0.25</InitControls>
      <GoalControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</GoalControls>
    </Retractarm>
    <!-- Pick / Place: the gripper control of madar_<hand>_hand_<section>.cntr (base and arm pinned at the section): 1 open <-> 0 closed on the glass; <Graspcontrols> is the closed (grasp) vector; attach <Obj> to <Link> (12 left_tool_link, 23 right_tool_link) -->
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_1.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_1.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_prep_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_2.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_prep_2.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <!-- Prepare_drink: the arm on the glass's side (left for PREP-SECTION1, right for
         PREP-SECTION2) goes retracted -> bottle (InitControls -> GoalControls, arm set
         <ArmCont> = <Cont>), closes its gripper on the bottle (<HandCont>: HandInitControls 1
         open -> HandGoalControls 0 closed), attaches <Obj> to <Link>, carries it upright beside
         the glass (GlassPosition), tilts it 110 deg over the glass (PourControls: wrist 3 turns)
         and back (GlassPosition), puts it back on its spot (GoalControls), opens the gripper,
         detaches the bottle and retracts (InitControls); arm vectors are in <ArmCont>, hand
         vectors in <HandCont> -->
    <Prepare_drink robot="MADAR" glass="GLASS1" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>bottle</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_arm_prep.cntr</Cont>
      <ArmCont>../../controls/madar_left_arm_prep.cntr</ArmCont>
      <HandCont>../../controls/madar_left_hand_prep_bottle.cntr</HandCont>
      <InitControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</InitControls>
      <GoalControls>0.391493 0.584458 0.839267 0.576275 0.673324 0.75</GoalControls>
      <GlassPosition>0.397353 0.528121 0.85127 0.620609 0.679184 0.75</GlassPosition>
      <PourControls>0.397353 0.528121 0.85127 0.620609 0.679184 0.444444</PourControls>
      <HandInitControls>1</HandInitControls>
      <HandGoalControls>0</HandGoalControls>
    </Prepare_drink>
    <Prepare_drink robot="MADAR" glass="GLASS2" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>bottle</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_arm_prep.cntr</Cont>
      <ArmCont>../../controls/madar_left_arm_prep.cntr</ArmCont>
      <HandCont>../../controls/madar_left_hand_prep_bottle.cntr</HandCont>
      <InitControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</InitControls>
      <GoalControls>0.391493 0.584458 0.839267 0.576275 0.673324 0.75</GoalControls>
      <GlassPosition>0.397353 0.528121 0.85127 0.620609 0.679184 0.75</GlassPosition>
      <PourControls>0.397353 0.528121 0.85127 0.620609 0.679184 0.444444</PourControls>
      <HandInitControls>1</HandInitControls>
      <HandGoalControls>0</HandGoalControls>
    </Prepare_drink>
    <Prepare_drink robot="MADAR" glass="GLASS3" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>bottle</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_arm_prep.cntr</Cont>
      <ArmCont>../../controls/madar_left_arm_prep.cntr</ArmCont>
      <HandCont>../../controls/madar_left_hand_prep_bottle.cntr</HandCont>
      <InitControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</InitControls>
      <GoalControls>0.391493 0.584458 0.839267 0.576275 0.673324 0.75</GoalControls>
      <GlassPosition>0.397353 0.528121 0.85127 0.620609 0.679184 0.75</GlassPosition>
      <PourControls>0.397353 0.528121 0.85127 0.620609 0.679184 0.444444</PourControls>
      <HandInitControls>1</HandInitControls>
      <HandGoalControls>0</HandGoalControls>
    </Prepare_drink>
    <Prepare_drink robot="MADAR" glass="GLASS4" section="PREP-SECTION1">
      <Rob>0</Rob>
      <Obj>bottle</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_arm_prep.cntr</Cont>
      <ArmCont>../../controls/madar_left_arm_prep.cntr</ArmCont>
      <HandCont>../../controls/madar_left_hand_prep_bottle.cntr</HandCont>
      <InitControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</InitControls>
      <GoalControls>0.391493 0.584458 0.839267 0.576275 0.673324 0.75</GoalControls>
      <GlassPosition>0.397353 0.528121 0.85127 0.620609 0.679184 0.75</GlassPosition>
      <PourControls>0.397353 0.528121 0.85127 0.620609 0.679184 0.444444</PourControls>
      <HandInitControls>1</HandInitControls>
      <HandGoalControls>0</HandGoalControls>
    </Prepare_drink>
    <Prepare_drink robot="MADAR" glass="GLASS1" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>bottle</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_arm_prep.cntr</Cont>
      <ArmCont>../../controls/madar_right_arm_prep.cntr</ArmCont>
      <HandCont>../../controls/madar_right_hand_prep_bottle.cntr</HandCont>
      <InitControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</InitControls>
      <GoalControls>0.608507 0.415542 0.160733 0.423725 0.326676 0.25</GoalControls>
      <GlassPosition>0.602647 0.471879 0.14873 0.379391 0.320816 0.25</GlassPosition>
      <PourControls>0.602647 0.471879 0.14873 0.379391 0.320816 0.555556</PourControls>
      <HandInitControls>1</HandInitControls>
      <HandGoalControls>0</HandGoalControls>
    </Prepare_drink>
    <Prepare_drink robot="MADAR" glass="GLASS2" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>bottle</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_arm_prep.cntr</Cont>
      <ArmCont>../../controls/madar_right_arm_prep.cntr</ArmCont>
      <HandCont>../../controls/madar_right_hand_prep_bottle.cntr</HandCont>
      <InitControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</InitControls>
      <GoalControls>0.608507 0.415542 0.160733 0.423725 0.326676 0.25</GoalControls>
      <GlassPosition>0.602647 0.471879 0.14873 0.379391 0.320816 0.25</GlassPosition>
      <PourControls>0.602647 0.471879 0.14873 0.379391 0.320816 0.555556</PourControls>
      <HandInitControls>1</HandInitControls>
      <HandGoalControls>0</HandGoalControls>
    </Prepare_drink>
    <Prepare_drink robot="MADAR" glass="GLASS3" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>bottle</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_arm_prep.cntr</Cont>
      <ArmCont>../../controls/madar_right_arm_prep.cntr</ArmCont>
      <HandCont>../../controls/madar_right_hand_prep_bottle.cntr</HandCont>
      <InitControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</InitControls>
      <GoalControls>0.608507 0.415542 0.160733 0.423725 0.326676 0.25</GoalControls>
      <GlassPosition>0.602647 0.471879 0.14873 0.379391 0.320816 0.25</GlassPosition>
      <PourControls>0.602647 0.471879 0.14873 0.379391 0.320816 0.555556</PourControls>
      <HandInitControls>1</HandInitControls>
      <HandGoalControls>0</HandGoalControls>
    </Prepare_drink>
    <Prepare_drink robot="MADAR" glass="GLASS4" section="PREP-SECTION2">
      <Rob>0</Rob>
      <Obj>bottle</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_arm_prep.cntr</Cont>
      <ArmCont>../../controls/madar_right_arm_prep.cntr</ArmCont>
      <HandCont>../../controls/madar_right_hand_prep_bottle.cntr</HandCont>
      <InitControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</InitControls>
      <GoalControls>0.608507 0.415542 0.160733 0.423725 0.326676 0.25</GoalControls>
      <GlassPosition>0.602647 0.471879 0.14873 0.379391 0.320816 0.25</GlassPosition>
      <PourControls>0.602647 0.471879 0.14873 0.379391 0.320816 0.555556</PourControls>
      <HandInitControls>1</HandInitControls>
      <HandGoalControls>0</HandGoalControls>
    </Prepare_drink>
    <!-- ===================== TABLE1: sections TABLE1-LEFT, TABLE1-RIGHT -->
    <!-- Approach_section / Retractarm: the six arm joints of madar_<hand>_arm_table1.cntr (base pinned there); retracted pose <-> the gripper (open) around the section's object -->
    <Approach_section robot="MADAR" hand="LEFT-HAND" location="TABLE1" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_table1.cntr</Cont>
      <InitControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</InitControls>
      <GoalControls>0.496426 0.667973 0.819222 0.512805 0.841919 0.75</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="LEFT-HAND" location="TABLE1" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_table1.cntr</Cont>
      <InitControls>0.496426 0.667973 0.819222 0.512805 0.841919 0.75</InitControls>
      <GoalControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="RIGHT-HAND" location="TABLE1" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_table1.cntr</Cont>
      <InitControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</InitControls>
      <GoalControls>0.636514 0.325512 0.220924 0.453564 0.291021 0.25</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="RIGHT-HAND" location="TABLE1" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_table1.cntr</Cont>
      <InitControls>0.636514 0.325512 0.220924 0.453564 0.291021 0.25</InitControls>
      <GoalControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="LEFT-HAND" location="TABLE1" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_table1.cntr</Cont>
      <InitControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</InitControls>
      <GoalControls>0.363486 0.674488 0.779076 0.546436 0.708979 0.75</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="LEFT-HAND" location="TABLE1" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_table1.cntr</Cont>
      <InitControls>0.363486 0.674488 0.779076 0.546436 0.708979 0.75</InitControls>
      <GoalControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="RIGHT-HAND" location="TABLE1" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_table1.cntr</Cont>
      <InitControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</InitControls>
      <GoalControls>0.503574 0.332027 0.180778 0.487195 0.158081 0.25</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="RIGHT-HAND" location="TABLE1" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_table1.cntr</Cont>
      <InitControls>0.503574 0.332027 0.180778 0.487195 0.158081 0.25</InitControls>
      <GoalControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</GoalControls>
    </Retractarm>
    <!-- Pick / Place: the gripper control of madar_<hand>_hand_<section>.cntr (base and arm pinned at the section): 1 open <-> 0 closed on the glass; <Graspcontrols> is the closed (grasp) vector; attach <Obj> to <Link> (12 left_tool_link, 23 right_tool_link) -->
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="TABLE1-LEFT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table1_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="TABLE1-RIGHT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table1_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <!-- ===================== TABLE2: sections TABLE2-LEFT, TABLE2-RIGHT -->
    <!-- Approach_section / Retractarm: the six arm joints of madar_<hand>_arm_table2.cntr (base pinned there); retracted pose <-> the gripper (open) around the section's object -->
    <Approach_section robot="MADAR" hand="LEFT-HAND" location="TABLE2" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_table2.cntr</Cont>
      <InitControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</InitControls>
      <GoalControls>0.496426 0.667973 0.819222 0.512805 0.841919 0.75</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="LEFT-HAND" location="TABLE2" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_table2.cntr</Cont>
      <InitControls>0.496426 0.667973 0.819222 0.512805 0.841919 0.75</InitControls>
      <GoalControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="RIGHT-HAND" location="TABLE2" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_table2.cntr</Cont>
      <InitControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</InitControls>
      <GoalControls>0.636514 0.325512 0.220924 0.453564 0.291021 0.25</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="RIGHT-HAND" location="TABLE2" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_table2.cntr</Cont>
      <InitControls>0.636514 0.325512 0.220924 0.453564 0.291021 0.25</InitControls>
      <GoalControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="LEFT-HAND" location="TABLE2" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_table2.cntr</Cont>
      <InitControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</InitControls>
      <GoalControls>0.363486 0.674488 0.779076 0.546436 0.708979 0.75</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="LEFT-HAND" location="TABLE2" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_left_arm_table2.cntr</Cont>
      <InitControls>0.363486 0.674488 0.779076 0.546436 0.708979 0.75</InitControls>
      <GoalControls>0.492838 0.381589 0.91253 0.705946 0.822448 0.750032</GoalControls>
    </Retractarm>
    <Approach_section robot="MADAR" hand="RIGHT-HAND" location="TABLE2" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_table2.cntr</Cont>
      <InitControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</InitControls>
      <GoalControls>0.503574 0.332027 0.180778 0.487195 0.158081 0.25</GoalControls>
    </Approach_section>
    <Retractarm robot="MADAR" hand="RIGHT-HAND" location="TABLE2" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Cont>../../controls/madar_right_arm_table2.cntr</Cont>
      <InitControls>0.503574 0.332027 0.180778 0.487195 0.158081 0.25</InitControls>
      <GoalControls>0.507162 0.618411 0.08747 0.294054 0.177552 0.249968</GoalControls>
    </Retractarm>
    <!-- Pick / Place: the gripper control of madar_<hand>_hand_<section>.cntr (base and arm pinned at the section): 1 open <-> 0 closed on the glass; <Graspcontrols> is the closed (grasp) vector; attach <Obj> to <Link> (12 left_tool_link, 23 right_tool_link) -->
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_left.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="TABLE2-LEFT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_left.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS2" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS3" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="LEFT-HAND" object="GLASS4" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>12</Link>
      <Cont>../../controls/madar_left_hand_table2_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS1" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass1</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS2" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass2</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS3" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass3</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
    <Pick robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_right.cntr</Cont>
      <InitControls>1</InitControls>
      <GoalControls>0</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Pick>
    <Place robot="MADAR" hand="RIGHT-HAND" object="GLASS4" section="TABLE2-RIGHT">
      <Rob>0</Rob>
      <Obj>glass4</Obj>
      <Link>23</Link>
      <Cont>../../controls/madar_right_hand_table2_right.cntr</Cont>
      <InitControls>0</InitControls>
      <GoalControls>1</GoalControls>
      <Graspcontrols>0</Graspcontrols>
    </Place>
  </Actions>
</Config>
