#!/usr/bin/env python3
"""Bridge between foresight and real Crazyflies through pycrazyswarm (Crazyswarm, ROS 1).

upload mode (a flight planned beforehand, from upload_plan.json):
  refuses a plan whose verdict is not flyable (the run failed, a flight ends short of its goal,
  limits broken, an obstacle drone that cannot fly) unless told --force; uploads the first two
  segments of every Crazyflie it flies (the agent's, and the obstacle drones' of --obstacle-ids),
  takes them off, sends each to its start, then starts every segment at its planned instant by one
  clock (obstacle drones in step with the agent) with relative=False, logs how late each start was,
  uploads segment k + 1 of a Crazyflie once its segment k has started (into the memory half that
  k - 1 used), and lands them all when the last flight has ended.
stream mode (the live loop, with `foresight run` on the realtime clock):
  takes off and goes to the start (the agent's: --start, or its start in --plan; the obstacle
  drones' from --plan), then sends the motion-capture positions of the agent and the obstacle
  drones to foresight's udp_mocap plugin and flies every full-state setpoint that the crazyswarm
  output streams, with cmdFullState, at the stream rate. A Crazyflie's first setpoint more than
  MAX_START_JUMP from where it hovers is refused (the whole flight lands). Setpoints older than
  --hold-after make the Crazyflie brake to rest from its last one; after --abort-after, or at its
  end datagram (whose verdict is printed), it is brought to rest, sent notifySetpointsStop (before
  any high-level command) and landed. With --sim the loop also advances pycrazyswarm's simulated
  clock, which stands still otherwise.

Datagrams (little-endian; docs/crazyswarm.md describes them):
  setpoint  '<4sII14d'   b"FSP1", sequence, crazyflie id, t, x, y, z, vx, vy, vz, ax, ay, az, yaw,
                         wx, wy, wz                                           (foresight -> bridge)
  end       '<4sIIIIIdd' b"FSPE", sequence, crazyflie id, verdict flags, obstacle collisions,
                         agent collisions, smallest obstacle clearance, distance to the goal
                                                                              (foresight -> bridge)
  mocap     '<4sIdIddd'  b"FMC1", sequence, t, crazyflie id, x, y, z           (bridge -> foresight)

Run it from the Crazyswarm scripts folder (ros_ws/src/crazyswarm/scripts), with the swarm file
that the crazyswarm output wrote as launch/crazyflies.yaml, e.g.
  python3 bridge.py upload --agent-id 1 --obstacle-ids 2 3 --plan out/run/crazyswarm/upload_plan.json [--sim]
  python3 bridge.py stream --agent-id 1 --obstacle-ids 2 3 --start -2.6 0 1.1
"""
import argparse
import json
import math
import os
import socket
import struct
import sys
import time

SETPOINT = struct.Struct("<4sII14d")
END = struct.Struct("<4sIIIIIdd")
MOCAP = struct.Struct("<4sIdIddd")
FLYABLE, SUCCESS, ENDS_AT_GOAL, LIMITS_CHECKED, LIMITS_RESPECTED = 1, 2, 4, 8, 16
TAKEOFF_HEIGHT = 1.0  # m
TAKEOFF_DURATION = 2.5  # s
GOTO_DURATION = 3.0  # s
LAND_HEIGHT = 0.04  # m
LAND_DURATION = 3.0  # s
AFTER_LAST_SEGMENT = 1.0  # s of hover after the last uploaded flight ends, before landing
MAX_START_JUMP = 0.1  # m: a first setpoint farther than this from where the Crazyflie hovers is refused
BRAKE_ACCELERATION = 2.0  # m/s^2 with which a Crazyflie whose stream stops is brought to rest


class Refusal(Exception):
    """A flight the bridge will not fly; the message says why."""


def verdict_text(flags, obstacle_collisions, agent_collisions, clearance):
    parts = ["flyable" if flags & FLYABLE else "NOT flyable",
             "the run %s" % ("succeeded" if flags & SUCCESS else "FAILED"),
             "ends at the goal" if flags & ENDS_AT_GOAL else "does NOT end at the goal at rest",
             "%d obstacle and %d agent collisions" % (obstacle_collisions, agent_collisions),
             "smallest obstacle clearance %.3f m" % clearance]
    if flags & LIMITS_CHECKED:
        parts.append("limits respected" if flags & LIMITS_RESPECTED else "limits BROKEN")
    return ", ".join(parts)


def check_verdict(plan, force):
    """Raises Refusal unless the plan's verdict says it is flyable (or `force`)."""
    verdict = plan.get("verdict")
    if verdict is None:
        raise Refusal("the plan has no verdict (written by an older foresight?): rerun the pipeline")
    if verdict["flyable"]:
        return
    reasons = "\n  ".join(verdict["reasons"])
    if not force:
        raise Refusal("the plan is not flyable:\n  %s\n(--force flies it anyway)" % reasons)
    print("flying a plan that is not flyable (--force):\n  %s" % reasons)


def crazyflie(by_id, crazyflie_id):
    if crazyflie_id not in by_id:
        raise Refusal("Crazyflie %d is not in the swarm file (it has %s)"
                      % (crazyflie_id, ", ".join(str(i) for i in sorted(by_id))))
    return by_id[crazyflie_id]


def take_off_to(cfs_and_starts, time_helper):
    for cf, _ in cfs_and_starts:
        cf.takeoff(targetHeight=TAKEOFF_HEIGHT, duration=TAKEOFF_DURATION)
    time_helper.sleep(TAKEOFF_DURATION + 0.5)
    for cf, start in cfs_and_starts:
        cf.goTo(list(start), yaw=0.0, duration=GOTO_DURATION)
    time_helper.sleep(GOTO_DURATION + 0.5)


def land(cfs, time_helper):
    for cf in cfs:
        cf.land(targetHeight=LAND_HEIGHT, duration=LAND_DURATION)
    time_helper.sleep(LAND_DURATION + 0.5)


# ---------------------------------------------------------------- upload


def upload_segment(cf, segment, directory):
    import uav_trajectory  # pycrazyswarm's scripts folder
    trajectory = uav_trajectory.Trajectory()
    trajectory.loadcsv(os.path.join(directory, segment["file"]))
    cf.uploadTrajectory(segment["trajectory_id"], segment["piece_offset"], trajectory)


def planned_flights(plan, args):
    """(name, Crazyflie id, entry) of the agent and of each obstacle drone of --obstacle-ids."""
    agent = next((a for a in plan["agents"] if a["crazyflie_id"] == args.agent_id), None)
    if agent is None:
        raise Refusal("the plan has no agent flown by Crazyflie %d" % args.agent_id)
    flights = [(agent["agent"], args.agent_id, agent)]
    drones = {d["crazyflie_id"]: d for d in plan.get("obstacles", [])}
    for crazyflie_id in args.obstacle_ids:
        drone = drones.get(crazyflie_id)
        if drone is None or not drone.get("segments"):
            raise Refusal("the plan has no flight for obstacle drone %d%s" % (
                crazyflie_id, "" if drone is None else ": " + drone.get("problem", "")))
        flights.append(("obstacle %d" % drone["obstacle"], crazyflie_id, drone))
    return flights


def upload(args, swarm):
    time_helper = swarm.timeHelper
    with open(args.plan) as file:
        plan = json.load(file)
    check_verdict(plan, args.force)
    directory = os.path.dirname(os.path.abspath(args.plan))
    by_id = swarm.allcfs.crazyfliesById
    flights = [(name, crazyflie(by_id, i), entry) for name, i, entry in planned_flights(plan, args)]
    for _, cf, entry in flights:
        for segment in entry["segments"][:2]:
            upload_segment(cf, segment, directory)
    take_off_to([(cf, entry["start_position"]) for _, cf, entry in flights], time_helper)

    # Every segment of every Crazyflie starts at its planned instant on one clock.
    starts = sorted((segment["start_time"], n, k) for n, (_, _, entry) in enumerate(flights)
                    for k, segment in enumerate(entry["segments"]))
    first_start = starts[0][0]
    t0 = time_helper.time()
    for start_time, n, k in starts:
        name, cf, entry = flights[n]
        segments = entry["segments"]
        planned = t0 + start_time - first_start
        while time_helper.time() < planned:
            time_helper.sleep(0.001)
        cf.startTrajectory(segments[k]["trajectory_id"], timescale=1.0, relative=False)
        print("%s: segment %d started %.1f ms late" % (name, k, 1000.0 * (time_helper.time() - planned)))
        if k >= 1 and k + 1 < len(segments):
            upload_segment(cf, segments[k + 1], directory)
    end = max(s["start_time"] + s["duration"] for _, _, entry in flights for s in entry["segments"])
    while time_helper.time() < t0 + end - first_start + AFTER_LAST_SEGMENT:
        time_helper.sleep(0.01)
    land([cf for _, cf, _ in flights], time_helper)


# ---------------------------------------------------------------- stream


class MocapSender:
    """Sends the positions Crazyswarm's motion capture reports, at most `rate` times a second."""

    def __init__(self, host, port, crazyflies, rate):
        self.socket = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.target = (host, port)
        self.crazyflies = crazyflies
        self.period = 1.0 / rate
        self.next_send = 0.0
        self.sequence = 0

    def send_if_due(self):
        now = time.monotonic()
        if now < self.next_send:
            return
        self.next_send = now + self.period
        for cf in self.crazyflies:
            x, y, z = cf.position()
            datagram = MOCAP.pack(b"FMC1", self.sequence, now, cf.id, x, y, z)
            self.sequence = (self.sequence + 1) & 0xFFFFFFFF
            self.socket.sendto(datagram, self.target)


class Pacer:
    """Runs the stream loop at `rate` on the wall clock (the setpoints come in real time). In
    pycrazyswarm's simulator time moves only when its time helper sleeps, so there each tick also
    advances the simulated clock by the same period."""

    def __init__(self, time_helper, rate, simulated):
        self.time_helper = time_helper
        self.rate = rate
        self.period = 1.0 / rate
        self.simulated = simulated
        self.next_tick = time.monotonic()

    def tick(self):
        if not self.simulated:
            self.time_helper.sleepForRate(self.rate)
            return
        self.time_helper.sleep(self.period)
        self.next_tick += self.period
        delay = self.next_tick - time.monotonic()
        if delay > 0.0:
            time.sleep(delay)


def brake_setpoint(last, elapsed):
    """The setpoint `elapsed` s after `last` (pos, vel, acc, yaw) when the Crazyflie brakes to rest
    from it at BRAKE_ACCELERATION: pos, vel, acc, and whether it is at rest."""
    position, velocity, yaw = last[0], last[1], last[3]
    speed = math.sqrt(sum(v * v for v in velocity))
    stop = speed / BRAKE_ACCELERATION
    if speed == 0.0 or elapsed >= stop:
        t = stop
        rest = [p + v * t - 0.5 * (v / speed if speed else 0.0) * BRAKE_ACCELERATION * t * t
                for p, v in zip(position, velocity)]
        return rest, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), yaw, True
    direction = [v / speed for v in velocity]
    t = elapsed
    pos = [p + v * t - 0.5 * d * BRAKE_ACCELERATION * t * t for p, v, d in zip(position, velocity, direction)]
    vel = [v - d * BRAKE_ACCELERATION * t for v, d in zip(velocity, direction)]
    acc = [-d * BRAKE_ACCELERATION for d in direction]
    return pos, vel, acc, yaw, False


class StreamedCrazyflie:
    """One Crazyflie of the stream: its last setpoint and whether its stream has ended."""

    def __init__(self, name, cf, hover):
        self.name = name
        self.cf = cf
        self.hover = hover  # where it waits for its first setpoint
        self.last = None  # (pos, vel, acc, yaw) of the last setpoint flown
        self.last_time = None  # wall time it arrived
        self.streamed = False
        self.ended = False
        self.at_rest = False

    def fly(self, fields, now):
        position = fields[4:7]
        if not self.streamed:
            jump = math.sqrt(sum((p - h) ** 2 for p, h in zip(position, self.hover)))
            if jump > MAX_START_JUMP:
                raise Refusal("%s's first setpoint (%.2f, %.2f, %.2f) is %.2f m from where it hovers "
                              "(%.2f, %.2f, %.2f), more than %.2f m: check --start"
                              % ((self.name,) + tuple(position) + (jump,) + tuple(self.hover) + (MAX_START_JUMP,)))
        self.streamed = True
        self.last = (position, fields[7:10], fields[10:13], fields[13])
        self.last_time = now
        self.cf.cmdFullState(position, fields[7:10], fields[10:13], fields[13], fields[14:17])

    def keep_alive(self, now, hold_after, abort_after):
        """Brakes to rest when the setpoints have stopped (or the stream has ended)."""
        if not self.streamed or self.at_rest:
            return
        elapsed = now - self.last_time
        if not self.ended and elapsed > abort_after:
            print("%s: no setpoint for %.1f s: landing" % (self.name, abort_after))
            self.ended = True
        if self.ended or elapsed > hold_after:
            pos, vel, acc, yaw, rest = brake_setpoint(self.last, elapsed if self.ended else elapsed - hold_after)
            self.cf.cmdFullState(pos, vel, acc, yaw, (0.0, 0.0, 0.0))
            self.at_rest = self.ended and rest

    def done(self):
        return self.at_rest or (self.ended and not self.streamed)


def stream_starts(args, plan):
    """Where the agent and each obstacle drone flown here hover before their first setpoint."""
    starts = {}
    if plan is not None:
        for agent in plan["agents"]:
            starts[agent["crazyflie_id"]] = agent["start_position"]
        for drone in plan.get("obstacles", []):
            if drone.get("segments"):
                starts[drone["crazyflie_id"]] = drone["start_position"]
    if args.start is not None:
        starts[args.agent_id] = args.start
    if args.agent_id not in starts:
        raise Refusal("stream needs the agent's start: --start X Y Z, or --plan")
    return starts


def stream(args, swarm):
    time_helper = swarm.timeHelper
    by_id = swarm.allcfs.crazyfliesById
    plan = None
    if args.plan:
        with open(args.plan) as file:
            plan = json.load(file)
    starts = stream_starts(args, plan)
    flown_ids = [args.agent_id] + [i for i in args.obstacle_ids if i in starts]
    measured = [crazyflie(by_id, i) for i in [args.agent_id] + args.obstacle_ids]
    flights = {i: StreamedCrazyflie("Crazyflie %d" % i, crazyflie(by_id, i), starts[i]) for i in flown_ids}
    mocap = MocapSender(args.mocap_host, args.mocap_port, measured, args.mocap_rate)
    receiver = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    receiver.bind((args.listen_host, args.setpoint_port))
    receiver.setblocking(False)
    take_off_to([(f.cf, f.hover) for f in flights.values()], time_helper)
    print("ready: start `foresight run` now (flying %s)" % ", ".join(str(i) for i in flown_ids))

    pacer = Pacer(time_helper, args.rate, args.sim)
    expected_sequence = 0
    lost = 0
    try:
        while not all(f.done() for f in flights.values()):
            mocap.send_if_due()
            now = time.monotonic()
            latest = {}
            while True:
                try:
                    datagram = receiver.recv(2048)
                except BlockingIOError:
                    break
                if len(datagram) in (SETPOINT.size, END.size) and datagram[:4] in (b"FSP1", b"FSPE"):
                    sequence = struct.unpack_from("<I", datagram, 4)[0]
                    lost += max(0, sequence - expected_sequence)
                    expected_sequence = sequence + 1
                if len(datagram) == SETPOINT.size and datagram[:4] == b"FSP1":
                    fields = SETPOINT.unpack(datagram)
                    if fields[2] in flights:
                        latest[fields[2]] = fields
                elif len(datagram) == END.size and datagram[:4] == b"FSPE":
                    fields = END.unpack(datagram)
                    if fields[2] == args.agent_id:
                        print("end of the stream: %s" % verdict_text(*fields[3:7]))
                    if fields[2] in flights:
                        flights[fields[2]].ended = True
            for crazyflie_id, fields in latest.items():
                flights[crazyflie_id].fly(fields, now)
            for flight in flights.values():
                flight.keep_alive(now, args.hold_after, args.abort_after)
            pacer.tick()
    finally:
        print("setpoint datagrams lost: %d" % lost)
        for flight in flights.values():
            if flight.streamed:
                flight.cf.notifySetpointsStop()
        land([f.cf for f in flights.values()], time_helper)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mode", choices=["stream", "upload"])
    parser.add_argument("--agent-id", type=int, required=True, help="the agent's Crazyflie id")
    parser.add_argument("--obstacle-ids", type=int, nargs="*", default=[],
                        help="the obstacle drones' ids: flown from --plan, and measured in stream mode")
    parser.add_argument("--start", type=float, nargs=3, help="stream: the agent's start (default: from --plan)")
    parser.add_argument("--plan", help="the upload_plan.json the crazyswarm output wrote (upload; stream: starts)")
    parser.add_argument("--force", action="store_true", help="upload: fly a plan whose verdict is not flyable")
    parser.add_argument("--listen-host", default="127.0.0.1", help="stream: where setpoints arrive")
    parser.add_argument("--setpoint-port", type=int, default=50100, help="stream: crazyswarm's bridge_port")
    parser.add_argument("--rate", type=float, default=100.0, help="stream: loop rate (the stream_rate)")
    parser.add_argument("--mocap-host", default="127.0.0.1", help="stream: where udp_mocap listens")
    parser.add_argument("--mocap-port", type=int, default=50200, help="stream: udp_mocap's port")
    parser.add_argument("--mocap-rate", type=float, default=100.0, help="stream: positions per second")
    parser.add_argument("--hold-after", type=float, default=0.2, help="stream: s without a setpoint before braking")
    parser.add_argument("--abort-after", type=float, default=1.5, help="stream: s without a setpoint before landing")
    # The rest (--sim, --dt, --vis, ...) is Crazyswarm's; --sim is also read here.
    args, crazyswarm_args = parser.parse_known_args()
    args.sim = "--sim" in crazyswarm_args
    if args.mode == "upload" and not args.plan:
        parser.error("upload needs --plan")

    from pycrazyswarm import Crazyswarm  # only where Crazyswarm is installed
    swarm = Crazyswarm(args=crazyswarm_args)
    try:
        if args.mode == "stream":
            stream(args, swarm)
        else:
            upload(args, swarm)
    except Refusal as refusal:
        print("refused: %s" % refusal, file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
