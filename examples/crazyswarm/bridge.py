#!/usr/bin/env python3
"""Bridge between foresight and real Crazyflies through pycrazyswarm (Crazyswarm, ROS 1).

stream mode (the live loop, with `foresight run` on the realtime clock):
  takes off, goes to the agent's start, then sends the motion-capture positions of the agent and
  the obstacle drones to foresight's udp_mocap plugin and flies every full-state setpoint that the
  crazyswarm output streams, with cmdFullState, as it arrives (at the stream rate). If setpoints
  stop for --hold-after s it holds the last position; after --abort-after s, or at the end
  datagram, it sends notifySetpointsStop (before any high-level command) and lands.
upload mode (a flight planned beforehand):
  uploads the segments of upload_plan.json, takes off, goes to the start, starts each segment at
  its time with relative=False (uploading segment k + 1 while k flies, into the memory half that
  k - 1 used), then lands.

Datagrams (little-endian; docs/crazyswarm.md describes them):
  setpoint  '<4sII14d'  b"FSP1", sequence, crazyflie id, t, x, y, z, vx, vy, vz, ax, ay, az, yaw,
                        wx, wy, wz                                   (foresight -> bridge)
  end       '<4sII'     b"FSPE", sequence, crazyflie id              (foresight -> bridge)
  mocap     '<4sIdIddd' b"FMC1", sequence, t, crazyflie id, x, y, z   (bridge -> foresight)

Run it from the Crazyswarm scripts folder (ros_ws/src/crazyswarm/scripts), with the swarm file
that the crazyswarm output wrote as launch/crazyflies.yaml, e.g.
  python3 bridge.py stream --agent-id 1 --obstacle-ids 2 3 --start 0 0 1
  python3 bridge.py upload --agent-id 1 --plan out/run/crazyswarm/upload_plan.json [--sim]
"""
import argparse
import json
import os
import socket
import struct
import time

SETPOINT = struct.Struct("<4sII14d")
END = struct.Struct("<4sII")
MOCAP = struct.Struct("<4sIdIddd")
TAKEOFF_HEIGHT = 1.0  # m
TAKEOFF_DURATION = 2.5  # s
GOTO_DURATION = 3.0  # s
LAND_HEIGHT = 0.04  # m
LAND_DURATION = 3.0  # s
HOLD_PERIOD = 0.01  # s between hold setpoints: 100 Hz, like the stream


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


def take_off_to(cf, time_helper, start):
    cf.takeoff(targetHeight=TAKEOFF_HEIGHT, duration=TAKEOFF_DURATION)
    time_helper.sleep(TAKEOFF_DURATION + 0.5)
    cf.goTo(start, yaw=0.0, duration=GOTO_DURATION)
    time_helper.sleep(GOTO_DURATION + 0.5)


def land(cf, time_helper):
    cf.land(targetHeight=LAND_HEIGHT, duration=LAND_DURATION)
    time_helper.sleep(LAND_DURATION + 0.5)


def stream(args, swarm):
    time_helper = swarm.timeHelper
    by_id = swarm.allcfs.crazyfliesById
    cf = by_id[args.agent_id]
    mocap = MocapSender(args.mocap_host, args.mocap_port, [cf] + [by_id[i] for i in args.obstacle_ids],
                        args.mocap_rate)
    receiver = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    receiver.bind((args.listen_host, args.setpoint_port))
    receiver.settimeout(0.005)
    take_off_to(cf, time_helper, args.start)
    print("ready: start `foresight run` now")

    last = None
    last_time = None
    last_hold = 0.0
    expected_sequence = 0
    lost = 0
    while True:
        mocap.send_if_due()
        try:
            datagram = receiver.recv(2048)
        except socket.timeout:
            datagram = None
        now = time.monotonic()
        if datagram is not None and len(datagram) == SETPOINT.size and datagram[:4] == b"FSP1":
            fields = SETPOINT.unpack(datagram)
            lost += max(0, fields[1] - expected_sequence)
            expected_sequence = fields[1] + 1
            if fields[2] == args.agent_id:
                last = fields[3:]
                last_time = now
                cf.cmdFullState(last[1:4], last[4:7], last[7:10], last[10], last[11:14])
        elif datagram is not None and len(datagram) == END.size and datagram[:4] == b"FSPE":
            if END.unpack(datagram)[2] == args.agent_id:
                print("end of the stream")
                break
        if last_time is not None and now - last_time > args.abort_after:
            print("no setpoint for %.1f s: landing" % args.abort_after)
            break
        if last_time is not None and now - last_time > args.hold_after and now - last_hold >= HOLD_PERIOD:
            # Keep the setpoint stream alive (the firmware levels out after 500 ms without one).
            last_hold = now
            cf.cmdFullState(last[1:4], (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), last[10], (0.0, 0.0, 0.0))
    print("setpoint datagrams lost: %d" % lost)
    cf.notifySetpointsStop()
    land(cf, time_helper)


def upload_segment(cf, segment, directory):
    import uav_trajectory  # pycrazyswarm's scripts folder
    trajectory = uav_trajectory.Trajectory()
    trajectory.loadcsv(os.path.join(directory, segment["file"]))
    cf.uploadTrajectory(segment["trajectory_id"], segment["piece_offset"], trajectory)


def upload(args, swarm):
    time_helper = swarm.timeHelper
    cf = swarm.allcfs.crazyfliesById[args.agent_id]
    with open(args.plan) as file:
        plan = json.load(file)
    directory = os.path.dirname(os.path.abspath(args.plan))
    agent = next(a for a in plan["agents"] if a["crazyflie_id"] == args.agent_id)
    segments = agent["segments"]
    for segment in segments[:2]:
        upload_segment(cf, segment, directory)
    take_off_to(cf, time_helper, agent["start_position"])

    first_start = segments[0]["start_time"]
    t0 = time_helper.time()
    for k, segment in enumerate(segments):
        while time_helper.time() < t0 + segment["start_time"] - first_start:
            time_helper.sleep(0.001)
        cf.startTrajectory(segment["trajectory_id"], timescale=1.0, relative=False)
        if k >= 1 and k + 1 < len(segments):
            upload_segment(cf, segments[k + 1], directory)
    last = segments[-1]
    while time_helper.time() < t0 + last["start_time"] + last["duration"] - first_start + 1.0:
        time_helper.sleep(0.01)
    land(cf, time_helper)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mode", choices=["stream", "upload"])
    parser.add_argument("--agent-id", type=int, required=True, help="the agent's Crazyflie id")
    parser.add_argument("--obstacle-ids", type=int, nargs="*", default=[], help="the obstacle drones' ids")
    parser.add_argument("--start", type=float, nargs=3, default=[0.0, 0.0, 1.0], help="stream: the agent's start")
    parser.add_argument("--plan", help="upload: the upload_plan.json the crazyswarm output wrote")
    parser.add_argument("--listen-host", default="127.0.0.1", help="stream: where setpoints arrive")
    parser.add_argument("--setpoint-port", type=int, default=50100, help="stream: crazyswarm's bridge_port")
    parser.add_argument("--mocap-host", default="127.0.0.1", help="stream: where udp_mocap listens")
    parser.add_argument("--mocap-port", type=int, default=50200, help="stream: udp_mocap's port")
    parser.add_argument("--mocap-rate", type=float, default=100.0, help="stream: positions per second")
    parser.add_argument("--hold-after", type=float, default=0.2, help="stream: s without a setpoint before holding")
    parser.add_argument("--abort-after", type=float, default=1.5, help="stream: s without a setpoint before landing")
    # The rest (e.g. --sim, for a dry run of upload mode in pycrazyswarm's simulator) is Crazyswarm's.
    args, crazyswarm_args = parser.parse_known_args()
    if args.mode == "upload" and not args.plan:
        parser.error("upload needs --plan")

    from pycrazyswarm import Crazyswarm  # only where Crazyswarm is installed
    swarm = Crazyswarm(args=crazyswarm_args)
    if args.mode == "stream":
        stream(args, swarm)
    else:
        upload(args, swarm)


if __name__ == "__main__":
    main()
