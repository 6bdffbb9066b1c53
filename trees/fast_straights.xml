<?xml version="1.0" encoding="UTF-8"?>
<!--
  A variant of the seed agent with another speed strategy: it runs fast on straights and slows
  for curves. "speed up on straights" multiplies the speed scale the line-following nodes use:
  x1.5 once neither outer sensor has seen the line for 30 cm of travel (the line stayed under the
  middle sensors: a straight), x0.9 otherwise (a curve is coming or under way). The obstacle
  slow-down still halves whatever this gives. Everything else is the seed agent's.

  Every control period the parallel ticks "sense and drive" and then "apply motors":
    sense: sensor health (a broken encoder, a slipping wheel, a broken line element or ranger
           noticed and masked), odometry,
           line bits and ground history, lap check, obstacle slow-down;
    drive: a ReactiveFallback tried in priority order, every period.
  The mission is a set of ports of the main tree, declared where BehaviorTree.CPP declares them:
  in the main tree's <SubTree> model in <TreeNodesModel> at the end, with challenge 1's values as
  defaults; nodes read them as {key}. laps_before_turn: the lap counts after which to turn around,
  ";"-separated, empty for never; laps_total: laps before stopping on the start line, -1 for
  never; start_line_behind: how far behind the starting position the start line is.
  `bt-linebot run` passes the challenge's own values.
  The dialect is BehaviorTree.CPP v4's (Groot2 opens this file): ReactiveSequence and
  ReactiveFallback tick from the first child every period, Sequence resumes at a running child.
  Parameters are the paper's where it gives them. Edit any attribute to tune; see docs/agent.md.
-->
<root BTCPP_format="4" main_tree_to_execute="FastStraights">

  <BehaviorTree ID="FastStraights">
    <Parallel name="control step" success_count="1" failure_count="1">
      <ReactiveSequence name="sense and drive">
        <EncoderHealth name="encoder health" dead_distance="0.02" min_counts="20"/>
        <WheelSlipHealth name="wheel slip health" straight_distance="0.30" min_slip="0.02"/>
        <UpdateOdometry name="odometry"/>
        <LineSensorHealth name="line sensor health" lit_readings="3" dark_events="2"/>
        <RangerHealth name="ranger health" stuck_turn="45" stuck_travel="0.10"/>
        <ReadSensors name="read sensors" history_size="100"/>
        <LapCheck name="lap check" window="0.05" start_tolerance="0.125" start_line_behind="{start_line_behind}"
                  min_lap_distance="1.0"/>
        <ObstacleSlowDown name="obstacle slow-down" slow_range="40" factor="0.5"/>
        <SpeedUpOnStraights name="speed up on straights" straight_scale="1.5" curve_scale="0.9"
                            straight_distance="0.30"/>
        <ReactiveFallback name="drive">
          <StopOnStartLine name="stop on the start line" laps_total="{laps_total}" stop_offset="0.08"/>
          <TurnAround name="turn around" laps_before_turn="{laps_before_turn}" angle="180" speed="60"/>
          <SubTree ID="WallFollow" name="wall follow"/>
          <FollowLine name="follow line" kp="19" base_speed="60"/>
          <TightCurveRecovery name="tight-curve recovery" gain="9" kp="19" base_speed="60" min_weight="150"
                              recent_distance="0.20" ignore_isolated="true" dominance="2"/>
          <GapCrossing name="gap crossing" base_speed="60" lookback="0.10"/>
        </ReactiveFallback>
      </ReactiveSequence>
      <ApplyMotors name="apply motors"/>
    </Parallel>
  </BehaviorTree>

  <!-- The paper's OBSTACLE state, step by step. A Sequence: once started it is seen through. -->
  <BehaviorTree ID="WallFollow">
    <Sequence name="go round the obstacle">
      <ApproachObstacle name="approach" close_range="11" confirm_time="0.03" curvature_window="0.12"/>
      <RotateInPlace name="rotate right 90" angle="-90" speed="50"/>
      <ReactiveFallback name="round the obstacle">
        <FindRememberedLine name="choose the right line" tolerance="0.08" min_ahead="0.25" min_corners="1" bend="5.0"
                            confirm_distance="0.010"/>
        <FollowWall name="follow the wall on the left" min_distance="17" max_distance="25" kp="3"
                    speed="40" lost_range="40"/>
        <TurnCorner name="corner" forward="0.20" blind_forward="0.10" speed="40"/>
      </ReactiveFallback>
      <RejoinLine name="rejoin the line" forward="0.08" speed="40" aligned_turn="45"/>
    </Sequence>
  </BehaviorTree>

  <!-- The palette (Groot2 reads it): the main tree's ports (the mission) and every node this file
       uses, with types, defaults and descriptions. `bt-linebot models` writes all of them. -->
  <TreeNodesModel>
    <SubTree ID="FastStraights">
      <input_port name="laps_before_turn" type="std::vector&lt;int&gt;" default="2">Lap counts after which to turn around, in order (empty: never).</input_port>
      <input_port name="laps_total" type="int" default="3">Laps after which to stop on the start line (-1: never).</input_port>
      <input_port name="start_line_behind" type="double" default="0.10">How far (m) behind the starting position the start line is.</input_port>
    </SubTree>
    <SubTree ID="WallFollow"/>
    <Action ID="ApplyMotors">
      <input_port name="max_command" type="double" default="100.0">Largest motor command magnitude (the robot's: 100).</input_port>
    </Action>
    <Action ID="ApproachObstacle">
      <input_port name="close_range" type="int" default="11">Front range (cm) at which the obstacle is close.</input_port>
      <input_port name="confirm_time" type="double" default="0.03">Time (s) the obstacle must stay close.</input_port>
      <input_port name="curvature_window" type="double" default="0.12">Travel (m) before the meeting point over which the line's curvature is measured.</input_port>
      <input_port name="max_curvature" type="double" default="8.0">Largest curvature (1/m) believed: a tighter bend is a wiggle.</input_port>
      <input_port name="clearance" type="int" default="0">Front range (cm) to back away to, once confirmed, from a nearer obstacle (0: never).</input_port>
      <input_port name="max_back" type="double" default="0.05">Travel (m) to back away at most.</input_port>
      <input_port name="back_speed" type="double" default="30.0">Motor command while backing away.</input_port>
      <input_port name="side_range" type="int" default="0">Side range (cm) at which an obstacle on the inside of a curve is close (0: never).</input_port>
      <input_port name="side_margin" type="double" default="0.02">Clearance (m) beyond the body's swept band within which a side reading counts.</input_port>
      <input_port name="memory_range" type="int" default="0">Range (cm) under which the points the rangers' rays meet are remembered (0: never).</input_port>
      <input_port name="memory_close" type="int" default="5">Distance (cm) from the body's edge at which a remembered point in the swept band is close.</input_port>
      <input_port name="memory_travel" type="double" default="0.4">Travel (m) after which a remembered point is forgotten.</input_port>
    </Action>
    <Action ID="EncoderHealth">
      <input_port name="dead_distance" type="double" default="0.02">Model wheel travel (m) without a count that makes an encoder dead.</input_port>
      <input_port name="min_counts" type="int" default="20">Counts the other encoder must give meanwhile.</input_port>
    </Action>
    <Action ID="FindRememberedLine">
        <input_port name="tolerance" type="double" default="0.1">Largest distance (m) from the remembered line's continuation.</input_port>
        <input_port name="min_ahead" type="double" default="0.25">Distance (m) along the remembered line past the meeting point before a line counts.</input_port>
        <input_port name="min_corners" type="int" default="1">Corners to turn before a line may be accepted.</input_port>
        <input_port name="confirm_distance" type="double" default="0.004">Travel (m) over which the line must stay seen.</input_port>
        <input_port name="bend" type="double" default="0.0">Largest curvature (1/m) the line may take either way under the obstacle (0: only the one measured).</input_port>
        <input_port name="min_crossing" type="double" default="-45.0">Least clockwise angle (degrees) from the heading to the expected line direction.</input_port>
        <input_port name="max_crossing" type="double" default="135.0">Largest clockwise angle (degrees) from the heading to the expected line direction.</input_port>
        <input_port name="bend_max_crossing" type="double" default="120.0">The same, for a line that only the bend either way places where it is.</input_port>
        <input_port name="gap_margin" type="double" default="0.0">Distance (m) past a straight line's expected position, with no line seen, that makes it a gap (0: never).</input_port>
        <input_port name="gap_curvature" type="double" default="1.0">Largest measured curvature (1/m) of a line that may have a gap beyond the obstacle.</input_port>
    </Action>
    <Action ID="FollowLine">
      <input_port name="kp" type="double" default="19.0">Proportional gain (the paper: 19).</input_port>
      <input_port name="base_speed" type="double" default="60.0">Motor command at zero error (the paper: 60).</input_port>
      <input_port name="weights" type="std::vector&lt;double&gt;" default="-3.0;-1.0;0.0;1.0;3.0">Sensor weights, leftmost first.</input_port>
    </Action>
    <Action ID="FollowWall">
      <input_port name="min_distance" type="int" default="17">Near edge of the band (cm, left ranger).</input_port>
      <input_port name="max_distance" type="int" default="25">Far edge of the band (cm, left ranger).</input_port>
      <input_port name="kp" type="double" default="3.0">Motor command difference per cm outside the band.</input_port>
      <input_port name="speed" type="double" default="40.0">Forward motor command.</input_port>
      <input_port name="lost_range" type="int" default="40">Left range (cm) from which the wall counts as ended.</input_port>
      <input_port name="front_min" type="int" default="12">Front range (cm) under which to turn right on the spot.</input_port>
      <input_port name="back_off" type="int" default="10">Left range (cm) under which to turn right on the spot.</input_port>
      <input_port name="clear_turn" type="double" default="18.0">Degrees to turn right on the spot after losing a wall nearer than back_off.</input_port>
    </Action>
    <Action ID="GapCrossing">
      <input_port name="base_speed" type="double" default="60.0">Motor command while crossing.</input_port>
      <input_port name="kp_heading" type="double" default="60.0">Motor command difference per radian of heading error.</input_port>
      <input_port name="lookback" type="double" default="0.1">Travel (m) over which the line's direction is measured.</input_port>
    </Action>
    <Action ID="LapCheck">
      <input_port name="window" type="double" default="0.05">Travel (m) within which all sensors must have seen the line.</input_port>
      <input_port name="start_tolerance" type="double" default="0.125">Distance (m) from the start line's position that counts.</input_port>
      <input_port name="start_line_behind" type="double" default="0.1">How far (m) behind the starting position the start line is.</input_port>
      <input_port name="min_lap_distance" type="double" default="1.0">Travel (m) needed between two laps.</input_port>
      <input_port name="snap_heading" type="double" default="45.0">Snap the heading on a lap when within this many degrees.</input_port>
      <input_port name="heading_tolerance" type="double" default="30.0">Largest angle (degrees) between the heading and the start line's normal for a line to count.</input_port>
      <input_port name="drift_per_metre" type="double" default="0.05">Growth (m per m travelled since the last lap) of the distance from the start line's position that counts.</input_port>
      <input_port name="max_tolerance" type="double" default="0.5">Largest distance (m) from the start line's position that counts.</input_port>
      <input_port name="min_lit" type="int" default="4">Sensors that must see the line in one reading of the window.</input_port>
      <input_port name="min_readings" type="int" default="2">Readings of the window in which each sensor must have seen the line.</input_port>
      <input_port name="after_obstacle" type="double" default="0.15">Travel (m) after an obstacle manoeuvre before a line counts.</input_port>
    </Action>
    <Action ID="LineSensorHealth">
      <input_port name="lit_readings" type="int" default="3">Readings in a row an element must be the odd one lit (stuck at 1).</input_port>
      <input_port name="min_lit_distance" type="double" default="0.03">Travel (m) an element must stay lit before it can be stuck at 1.</input_port>
      <input_port name="dark_events" type="int" default="2">Times the line must pass an inner element unseen (stuck at 0).</input_port>
      <input_port name="cross_distance" type="double" default="0.02">Travel (m) within which the line passing an element counts.</input_port>
      <input_port name="sweep_distance" type="double" default="0.03">Travel (m) the line may stay on an outer element's neighbour and still sweep onto it.</input_port>
      <input_port name="outer_dark_distance" type="double" default="0.3">Travel (m) an outer element must be dark before a bar convicts it.</input_port>
      <input_port name="infer_distance" type="double" default="0.03">Travel (m) after its neighbour that a masked element reads the line.</input_port>
    </Action>
    <Action ID="ObstacleSlowDown">
      <input_port name="slow_range" type="int" default="40">Front range (cm) under which to slow down.</input_port>
      <input_port name="factor" type="double" default="0.5">Speed multiplier while slowed (the paper: half).</input_port>
      <input_port name="side_range" type="int" default="0">Side range (cm) under which to slow down too (0: the front ranger alone).</input_port>
      <input_port name="hold_distance" type="double" default="0.0">Travel (m) after the last reading under a range during which the robot stays slowed.</input_port>
    </Action>
    <Action ID="RangerHealth">
      <input_port name="stuck_turn" type="double" default="45.0">Degrees turned with an unchanged reading that make a ranger stuck.</input_port>
      <input_port name="stuck_travel" type="double" default="0.1">Forward travel (m) with an unchanged front reading that makes it stuck.</input_port>
      <input_port name="sudden_range" type="int" default="15">Range (cm) not believed when a ranger reads it first (from nothing).</input_port>
      <input_port name="side_travel" type="double" default="0.5">Line-following travel (m) with a side ranger unchanged at its minimum that makes it stuck.</input_port>
      <input_port name="blind_side" type="int" default="25">Side range (cm) both sides must see for a silent front to be blind.</input_port>
    </Action>
    <Action ID="ReadSensors">
      <input_port name="history_size" type="int" default="100">Readings kept in the ground history (the paper: 100).</input_port>
    </Action>
    <Action ID="RejoinLine">
        <input_port name="forward" type="double" default="0.08">Travel (m) before turning: the sensor bar's distance ahead of the axle.</input_port>
        <input_port name="speed" type="double" default="40.0">Motor command, forward and while rotating.</input_port>
        <input_port name="aligned_turn" type="double" default="45.0">Angle (degrees) to the heading under which a line still under the bar is left to line following.</input_port>
        <input_port name="min_turn" type="double" default="20.0">Degrees to turn before the centre sensor counts (at most half the expected turn).</input_port>
        <input_port name="overshoot" type="double" default="90.0">Degrees past the expected turn to go on looking for the line.</input_port>
        <input_port name="max_turn" type="double" default="200.0">Degrees to turn at most.</input_port>
        <input_port name="confirm_turn" type="double" default="2.0">Degrees over which the centre sensor must keep seeing the line.</input_port>
        <input_port name="still_seen" type="double" default="0.02">Travel (m) at the end of the forward stretch over which a line still seen runs along the heading.</input_port>
        <input_port name="near_gaps" type="bool" default="false">Forget the ground history's readings on success, turn back to the direction chosen when the search finds nothing, and take a line as still under the bar only if seen at the very end (gaps near obstacles).</input_port>
    </Action>
    <Action ID="RotateInPlace">
      <input_port name="angle" type="double" default="-90.0">Rotation in degrees, counter-clockwise positive (-90: right).</input_port>
      <input_port name="speed" type="double" default="50.0">Motor command magnitude while rotating.</input_port>
    </Action>
    <Action ID="SpeedUpOnStraights">
      <input_port name="straight_scale" type="double" default="1.5">Speed multiplier on straights.</input_port>
      <input_port name="curve_scale" type="double" default="0.9">Speed multiplier in curves.</input_port>
      <input_port name="straight_distance" type="double" default="0.3">Travel (m) without an outer detection that makes a straight.</input_port>
    </Action>
    <Action ID="StopOnStartLine">
      <input_port name="laps_total" type="int" default="-1">Laps after which to stop on the start line (-1: never).</input_port>
      <input_port name="stop_offset" type="double" default="0.08">Travel (m) after the lap's detection before stopping.</input_port>
      <input_port name="rest_speed" type="double" default="0.005">Speed (m/s) below which the robot is at rest.</input_port>
      <input_port name="min_command" type="double" default="30.0">Least forward motor command while driving on to the line.</input_port>
    </Action>
    <Action ID="TightCurveRecovery">
      <input_port name="gain" type="double" default="9.0">Error multiplier toward the heavy side (the paper: 9).</input_port>
      <input_port name="kp" type="double" default="19.0">Proportional gain, as in follow line.</input_port>
      <input_port name="base_speed" type="double" default="60.0">Base motor command, as in follow line.</input_port>
      <input_port name="outer_weight" type="double" default="3.0">Weight of the outer sensors (the error they alone give).</input_port>
      <input_port name="min_weight" type="int" default="150">Recency weight one side needs to count as the line's side.</input_port>
      <input_port name="recent_distance" type="double" default="0.2">Only detections within this travel (m) count as recent.</input_port>
      <input_port name="ignore_isolated" type="bool" default="true">Ignore outer detections no line leaving the bar explains (noise).</input_port>
      <input_port name="since_centre" type="bool" default="true">Ignore outer detections older than the line's last pass under the centre sensor.</input_port>
      <input_port name="dominance" type="double" default="2.0">How many times the other side the heavy side must weigh.</input_port>
      <input_port name="settled_distance" type="double" default="0.0">Travel (m) the inner sensors saw the line after the heavy side's outer one that makes the loss a track interruption (0: never).</input_port>
    </Action>
    <Action ID="TurnAround">
      <input_port name="laps_before_turn" type="std::vector&lt;int&gt;" default="">Lap counts after which to turn around, in order (empty: never).</input_port>
      <input_port name="angle" type="double" default="180.0">Rotation in degrees, counter-clockwise positive.</input_port>
      <input_port name="speed" type="double" default="60.0">Motor command magnitude while rotating.</input_port>
    </Action>
    <Action ID="TurnCorner">
      <input_port name="forward" type="double" default="0.2">Travel (m) past a wall's end before turning.</input_port>
      <input_port name="blind_forward" type="double" default="0.1">Travel (m) before turning at a blind corner.</input_port>
      <input_port name="speed" type="double" default="40.0">Motor command, forward and while rotating.</input_port>
      <input_port name="max_turn" type="double" default="90.0">Degrees to turn left before going forward again.</input_port>
    </Action>
    <Action ID="UpdateOdometry"/>
    <Action ID="WheelSlipHealth">
      <input_port name="straight_distance" type="double" default="0.3">Travel (m) with the line under the centre that makes a straight to measure.</input_port>
      <input_port name="max_turn_rate" type="double" default="30.0">Largest heading slope (degrees per metre) of a stretch taken as a straight.</input_port>
      <input_port name="trim_distance" type="double" default="0.1">Travel (m) left out at each end of a straight (a curve's approach).</input_port>
      <input_port name="evidence_distance" type="double" default="1.0">Straight travel (m) measured before a slip is believed.</input_port>
      <input_port name="agreement" type="double" default="4.0">Largest difference (degrees per metre) of a straight's slope from the median that agrees.</input_port>
      <input_port name="min_slip" type="double" default="0.02">Least slip (fraction of the wheel's travel) believed.</input_port>
    </Action>
  </TreeNodesModel>

</root>
