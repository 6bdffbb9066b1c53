"""The headless kinematic simulator of the Micro-Rato.

One control step (10 ms by default) does, in order:

1. clip the two motor commands to -100..100 and turn them into target wheel speeds, each with its
   own multiplicative motor noise for this step;
2. for each physics sub-step, let each wheel's speed follow its target with a first-order response
   (time constant ``motor_time_constant``); the wheel's travel over the sub-step is integrated
   exactly, the encoders count that travel, and the ground moves by the travel times ``1 + slip``
   (slip noise drawn per step and wheel), so odometry drifts the way it does on a real floor;
3. move the body along the exact circular arc of those ground travels, then push it out of any
   obstacle it overlaps and record the contact;
4. read the sensors at the new pose: five ground elements against the painted area, three rangers
   cast against the obstacles, and the quantised cumulative encoder counts.

A scenario's ``faults`` act at those same points (:mod:`bt_linebot.sim.faults`): on the commands
after clipping, on the ground travel, and on each sensor's reading.

The hot loop uses plain floats and ``math``; everything that can be computed from the world is
computed once in the constructor.
"""

from __future__ import annotations

import math

import numpy as np

from bt_linebot.pose import Pose
from bt_linebot.scenario.world import World
from bt_linebot.sim.faults import FaultSchedule
from bt_linebot.sim.line_sensors import LineSensors
from bt_linebot.sim.noise import NoiseStream
from bt_linebot.sim.observation import Observation
from bt_linebot.sim.obstacles import NEAR_BODY, Contact, ObstacleField
from bt_linebot.sim.rangers import Rangers

COMMAND_LIMIT = 100.0
"""Motor commands are clipped to -COMMAND_LIMIT..COMMAND_LIMIT."""

_NO_CONTACTS: tuple[Contact, ...] = ()


class Simulation:
    """Kinematics, motors, sensors and contacts of one robot in one world.

    Args:
        world: The compiled scenario (robot constants and noise levels included).
        seed: Seed of the one random generator of the run; None uses ``world.seed``.

    Attributes:
        world: The world.
        seed: The seed in use.
        time: Sim time of the last observation, seconds.
        steps: Control steps taken since ``reset``.
        contacts: Contacts with obstacles during the last step (empty almost always).
        speed: Ground speed of the faster-moving wheel over the last step, m/s (0 only at rest).
        distance: Ground distance travelled by the body centre since ``reset``.
    """

    def __init__(self, world: World, seed: int | None = None) -> None:
        self.world = world
        self.seed = int(world.seed if seed is None else seed)
        cfg = world.robot
        self.config = cfg
        self.dt = float(cfg.control_period)
        self.substeps = int(cfg.physics_substeps)
        if self.substeps < 1 or self.dt <= 0:
            raise ValueError("control_period must be > 0 and physics_substeps >= 1")
        sub_dt = self.dt / self.substeps
        tau = float(cfg.motor_time_constant)
        # Exact first-order response over one sub-step at constant target T:
        #   v_end = T + (v - T) * decay, travel = T * sub_dt + (v - T) * lag.
        self._decay = math.exp(-sub_dt / tau) if tau > 0 else 0.0
        self._lag = tau * (1.0 - self._decay) if tau > 0 else 0.0
        self._sub_dt = sub_dt
        self._speed_per_command = float(cfg.speed_at_100) / COMMAND_LIMIT
        self._wheel_base = float(cfg.wheel_base)
        self._counts_per_metre = 1.0 / cfg.metres_per_count
        self._body_radius = float(cfg.body_radius)

        self.line_sensors = LineSensors(world.paint, cfg.line_sensor_ahead, cfg.line_sensor_offsets)
        # Farthest a sub-step can move the body (5-sigma noise), for the contact grid's margin.
        noise = world.noise
        max_sub_travel = (
            1.2 * cfg.speed_at_100 * sub_dt * (1.0 + 5.0 * noise.motor) * (1.0 + 5.0 * noise.slip)
        )
        self.field = ObstacleField(
            world.obstacles, self._body_radius, self._body_radius + float(cfg.ranger_max), max_sub_travel
        )
        # Broken sensors and motors (None without faults: the hooks below cost one test each).
        self.faults: FaultSchedule | None = None
        if world.faults:
            self.faults = FaultSchedule(world.faults, cfg)
        self.rangers = Rangers(cfg, self.field, self.faults)
        self.reset()

    # ------------------------------------------------------------------ state
    def reset(self, pose: Pose | None = None) -> Observation:
        """Put the robot at rest at the world's start pose (or *pose*), with a fresh generator; observe.

        Args:
            pose: Where to put the robot instead of the scenario's start (tests and tools; a run
                always starts from the scenario's start).

        Returns:
            The observation at time 0.
        """
        self.rng = np.random.Generator(np.random.PCG64(self.seed))
        self._noise = NoiseStream(self.world.noise, self.rng)
        if self.faults is not None:
            self.faults.reset(self.rng)
        start = self.world.robot_start if pose is None else pose
        self._x = float(start.x)
        self._y = float(start.y)
        self._h = float(start.heading)
        self._vl = 0.0
        self._vr = 0.0
        self._enc_l = 0.0
        self._enc_r = 0.0
        self.steps = 0
        self.time = 0.0
        self.speed = 0.0
        self.distance = 0.0
        self.contacts: tuple[Contact, ...] = _NO_CONTACTS
        self.observation = self._observe(self._noise.next_step())
        return self.observation

    @property
    def pose(self) -> Pose:
        """Ground truth pose (heading wrapped to -pi..pi). For the referee and tests, never the agent."""
        return Pose(self._x, self._y, math.remainder(self._h, math.tau))

    @property
    def wheel_speeds(self) -> tuple[float, float]:
        """Current wheel surface speeds (left, right), m/s, as the motors turn them."""
        return self._vl, self._vr

    @property
    def wheel_travel(self) -> tuple[float, float]:
        """Cumulative wheel surface travel (left, right) in metres, before quantisation to counts."""
        return self._enc_l, self._enc_r

    # ------------------------------------------------------------------ step
    def step(self, left: float, right: float) -> Observation:
        """Apply motor commands (-100..100, clipped) for one control period and observe.

        Args:
            left: Left motor command.
            right: Right motor command.

        Returns:
            The observation at the end of the period.
        """
        if left != left or right != right:  # NaN: an agent bug, not something to drive with
            raise ValueError(f"motor commands must be numbers, got ({left!r}, {right!r})")
        normals, flips = self._noise.next_step()
        limit = COMMAND_LIMIT
        left = limit if left > limit else (-limit if left < -limit else left)
        right = limit if right > limit else (-limit if right < -limit else right)
        faults = self.faults
        if faults is not None:
            left, right = faults.commands(self.time, left, right)
        k = self._speed_per_command
        target_l = left * k * (1.0 + normals[0])
        target_r = right * k * (1.0 + normals[1])
        slip_l = 1.0 + normals[2]
        slip_r = 1.0 + normals[3]
        if faults is not None:
            slip_l, slip_r = faults.slip(self.time, slip_l, slip_r)
        decay = self._decay
        lag = self._lag
        sub_dt = self._sub_dt
        b = self._wheel_base
        field = self.field
        x0 = x = self._x
        y0 = y = self._y
        h0 = h = self._h
        vl = self._vl
        vr = self._vr
        enc_l = self._enc_l
        enc_r = self._enc_r
        contacts: list[Contact] | None = None
        for _ in range(self.substeps):
            travel_l = target_l * sub_dt + (vl - target_l) * lag
            travel_r = target_r * sub_dt + (vr - target_r) * lag
            vl = target_l + (vl - target_l) * decay
            vr = target_r + (vr - target_r) * decay
            enc_l += travel_l
            enc_r += travel_r
            # Exact arc of the ground travels (inlined _arc: a call costs more than the arithmetic).
            dl = travel_l * slip_l
            dr = travel_r * slip_r
            ds = 0.5 * (dl + dr)
            half = 0.5 * (dr - dl) / b
            chord = ds * (math.sin(half) / half if (half > 1e-9 or half < -1e-9) else 1.0 - half * half / 6.0)
            mid = h + half
            nx = x + chord * math.cos(mid)
            ny = y + chord * math.sin(mid)
            h = h + 2.0 * half
            if field.grid and field.flags(nx, ny) & NEAR_BODY:
                nx, ny, contact = field.resolve(nx, ny)
                if contact is not None:
                    if field.overlaps(nx, ny):
                        # Pinched between obstacles: the body cannot move there at all.
                        nx, ny = x, y
                    if contacts is None:
                        contacts = []
                    contacts.append(contact)
            x = nx
            y = ny
        self._x = x
        self._y = y
        self._h = h
        self._vl = vl
        self._vr = vr
        self._enc_l = enc_l
        self._enc_r = enc_r
        self.contacts = _NO_CONTACTS if contacts is None else tuple(contacts)
        dt = self.dt
        moved = math.hypot(x - x0, y - y0)
        self.distance += moved
        # At rest means neither wheel moves over the ground: translation plus rotation at the rim.
        self.speed = (moved + abs(h - h0) * 0.5 * b) / dt
        self.steps += 1
        self.time = self.steps * dt
        self.observation = self._observe((normals, flips))
        return self.observation

    def _observe(self, noise: tuple[list[float], list[bool]]) -> Observation:
        """Read the sensors at the current pose with this step's noise."""
        normals, flips = noise
        x = self._x
        y = self._y
        c = math.cos(self._h)
        s = math.sin(self._h)
        line = self.line_sensors.read(x, y, c, s)
        if flips[0] or flips[1] or flips[2] or flips[3] or flips[4]:
            line = [bit != flip for bit, flip in zip(line, flips)]
        faults = self.faults
        if faults is not None:
            line = faults.line(self.time, line)
        ranges = self.rangers.read(x, y, c, s, normals, self.time)
        cpm = self._counts_per_metre
        encoders = (math.floor(self._enc_l * cpm), math.floor(self._enc_r * cpm))
        if faults is not None:
            encoders = faults.encoders(self.time, encoders)
        # tuple(line) has five bools (five sensors, checked in LineSensors) but its type is tuple[bool, ...].
        return Observation(self.time, tuple(line), ranges, encoders)  # type: ignore[arg-type]
