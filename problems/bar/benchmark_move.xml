<?xml version="1.0"?>
<!-- The seed's bartender benchmark study (seed §4.3) on our bar scene: a Move of the base (controls x, y, yaw)
     from HOME to TABLE1-EAST (5.06, 1.2, yaw pi), the far side of customer table 1; table1 blocks the
     straight motion, so the base has to go around it.
     Stage 1 sweeps the seed's planners and values, 10 runs each; stage 2 runs the best two of stage 1
     over 30 runs, plus the seed's own pick (RRTConnect, Range 1) as a reference when it is not one of
     them. Selection rule, per planner (all PRM samplers x thresholds count as one planner): highest
     success rate, then shortest median path length, then fewest median collision checks, then file
     order; the two best planners go to stage 2. Stage 2 was filled in from a run of stage 1;
     benchmarks/bartender_studies.py re-applies the rule and checks it. maxTime 10 s (the seed: 120 s):
     solving runs take under 2 s here.
     Run with kauthpy benchmark problems/bar/benchmark_move.xml -o OUT/move, seed 1, jobs 2
     (docs/benchmarks.md, "Bartender studies (seed §4.3)"). -->
<Benchmark Name="move: sweep">
  <Problem File="bench_move_prm.xml" PlannerAlias="PRM">
    <Samplers Values="random halton sdk gaussian"/>
    <Sweep Parameter="DistanceThreshold" Values="20 30 40 50"/>
  </Problem>
  <Problem File="bench_move_rrtconnect.xml" PlannerAlias="RRTConnect">
    <Sweep Parameter="Range" Values="0.5 1 1.5 2"/>
  </Problem>
  <Problem File="bench_move_lazyrrt.xml" PlannerAlias="LazyRRT">
    <Sweep Parameter="Range" Values="1 5 10 15"/>
  </Problem>
  <Parameter Name="maxTime" Value="10"/>
  <Parameter Name="runCount" Value="10"/>
  <Parameter Name="filename" Value="move_sweep.log"/>
</Benchmark>
<Benchmark Name="move: best two">
  <Problem File="bench_move_prm.xml" PlannerAlias="PRM">
    <Samplers Values="sdk"/>
    <Sweep Parameter="DistanceThreshold" Values="50"/>
  </Problem>
  <!-- the rule's second pick is the seed's conclusion itself -->
  <Problem File="bench_move_rrtconnect.xml" PlannerAlias="RRTConnect">
    <Sweep Parameter="Range" Values="1"/>
  </Problem>
  <Parameter Name="maxTime" Value="10"/>
  <Parameter Name="runCount" Value="30"/>
  <Parameter Name="filename" Value="move_best.log"/>
</Benchmark>
