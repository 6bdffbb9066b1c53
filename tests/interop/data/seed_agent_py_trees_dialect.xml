<?xml version="1.0" encoding="UTF-8"?>
<!-- trees/seed_agent.xml as it was before the BehaviorTree.CPP dialect (py_trees spellings, mission ports as attributes): old files must keep loading, and mean the same. -->
<!--
  The seed agent of the paper (Silva, "Development of an agent for a robot that follows a line",
  University of Aveiro), as a behaviour tree in the BehaviorTree.CPP v4 format.

  Every control period the parallel ticks "sense and drive" and then "apply motors":
    sense: odometry, line bits and ground history, lap check, obstacle slow-down;
    drive: a reactive fallback (memory="false") tried in priority order, every period.
  The mission is a set of ports of the main tree: laps_before_turn (the lap counts after which to
  turn around, ";"-separated, empty for never), laps_total (laps before stopping on the start
  line, -1 for never) and start_line_behind (how far behind the starting position the start line
  is). The defaults below are challenge 1's; `bt-linebot run` passes the challenge's own.
  Parameters are the paper's where it gives them. Edit any attribute to tune; see docs/agent.md.
-->
<root BTCPP_format="4" main_tree_to_execute="SeedAgent">

  <BehaviorTree ID="SeedAgent" laps_before_turn="2" laps_total="3"
                start_line_behind="0.10">
    <Parallel name="control step" policy="success_on_one">
      <Sequence name="sense and drive" memory="false">
        <EncoderHealth name="encoder health" dead_distance="0.02" min_counts="20"/>
        <WheelSlipHealth name="wheel slip health" straight_distance="0.30" min_slip="0.02"/>
        <UpdateOdometry name="odometry"/>
        <LineSensorHealth name="line sensor health" lit_readings="3" dark_events="2"/>
        <RangerHealth name="ranger health" stuck_turn="45" stuck_travel="0.10"/>
        <ReadSensors name="read sensors" history_size="100"/>
        <LapCheck name="lap check" window="0.05" start_tolerance="0.125" start_line_behind="{start_line_behind}"
                  min_lap_distance="1.0"/>
        <ObstacleSlowDown name="obstacle slow-down" slow_range="40" factor="0.5" side_range="30" hold_distance="0.20"/>
        <Fallback name="drive" memory="false">
          <StopOnStartLine name="stop on the start line" laps_total="{laps_total}" stop_offset="0.08"/>
          <TurnAround name="turn around" laps_before_turn="{laps_before_turn}" angle="180" speed="60"/>
          <SubTree ID="WallFollow" name="wall follow"/>
          <FollowLine name="follow line" kp="19" base_speed="60"/>
          <TightCurveRecovery name="tight-curve recovery" gain="9" kp="19" base_speed="60" min_weight="150"
                              recent_distance="0.20" ignore_isolated="true" dominance="2" settled_distance="0.08"/>
          <GapCrossing name="gap crossing" base_speed="60" lookback="0.10"/>
        </Fallback>
      </Sequence>
      <ApplyMotors name="apply motors"/>
    </Parallel>
  </BehaviorTree>

  <!-- The paper's OBSTACLE state, step by step. memory="true": once started it is seen through. -->
  <BehaviorTree ID="WallFollow">
    <Sequence name="go round the obstacle" memory="true">
      <ApproachObstacle name="approach" close_range="11" confirm_time="0.03" curvature_window="0.12" side_range="10" side_margin="0.03" clearance="10" memory_range="30" memory_close="5"/>
      <RotateInPlace name="rotate right 90" angle="-90" speed="50"/>
      <Fallback name="round the obstacle" memory="false">
        <FindRememberedLine name="choose the right line" tolerance="0.08" min_ahead="0.25" min_corners="1" bend="5.0"
                            confirm_distance="0.010"/>
        <FollowWall name="follow the wall on the left" min_distance="17" max_distance="25" kp="3"
                    speed="40" lost_range="40"/>
        <TurnCorner name="corner" forward="0.20" blind_forward="0.10" speed="40"/>
      </Fallback>
      <RejoinLine name="rejoin the line" forward="0.08" speed="40" aligned_turn="45"/>
    </Sequence>
  </BehaviorTree>

</root>
