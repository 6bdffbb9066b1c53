<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed agent with GentleStart (docs/examples/nodes/gentle_start.py) before "apply motors";
     docs/agent.md, "Writing a behaviour", runs it. -->
<root BTCPP_format="4" main_tree_to_execute="GentleSeedAgent">
  <BehaviorTree ID="GentleSeedAgent">
    <Parallel name="control step" success_count="1" failure_count="1">
      <ReactiveSequence name="sense and drive">
        <UpdateOdometry name="odometry"/>
        <ReadSensors name="read sensors" history_size="100"/>
        <LapCheck name="lap check" start_line_behind="{start_line_behind}"/>
        <ObstacleSlowDown name="obstacle slow-down"/>
        <ReactiveFallback name="drive">
          <StopOnStartLine name="stop on the start line" laps_total="{laps_total}"/>
          <TurnAround name="turn around" laps_before_turn="{laps_before_turn}"/>
          <SubTree ID="WallFollow" name="wall follow"/>
          <FollowLine name="follow line"/>
          <TightCurveRecovery name="tight-curve recovery"/>
          <GapCrossing name="gap crossing"/>
        </ReactiveFallback>
      </ReactiveSequence>
      <ReactiveSequence name="output">
        <GentleStart name="gentle start" ramp_time="1.0" start_scale="0.3"/>
        <ApplyMotors name="apply motors"/>
      </ReactiveSequence>
    </Parallel>
  </BehaviorTree>
  <BehaviorTree ID="WallFollow">
    <Sequence name="go round the obstacle">
      <ApproachObstacle name="approach"/>
      <RotateInPlace name="rotate right 90"/>
      <ReactiveFallback name="round the obstacle">
        <FindRememberedLine name="choose the right line" tolerance="0.08"/>
        <FollowWall name="follow the wall on the left"/>
        <TurnCorner name="corner"/>
      </ReactiveFallback>
      <RejoinLine name="rejoin the line"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="GentleSeedAgent">
      <input_port name="laps_before_turn" type="std::vector&lt;int&gt;" default="2"/>
      <input_port name="laps_total" type="int" default="3"/>
      <input_port name="start_line_behind" type="double" default="0.10"/>
    </SubTree>
  </TreeNodesModel>
</root>
