"""A fake pycrazyswarm for the bridge's tests: the calls examples/crazyswarm/bridge.py makes, with
a clock that moves only when its time helper sleeps (as pycrazyswarm's simulator's does) and a
Crazyflie that is where its last command put it. Every call is recorded with the simulated time
and, at exit, written as JSON to the file named by FAKE_CRAZYSWARM_LOG. The swarm file is the one
named by FAKE_CRAZYSWARM_YAML (ids and initial positions, as the simulator reads them).

Written for the tests from the API's documented behaviour; it flies nothing."""
import atexit
import json
import math
import os
import re

_calls = []


def _record(name, **fields):
    fields["call"] = name
    _calls.append(fields)


def _write_log():
    path = os.environ.get("FAKE_CRAZYSWARM_LOG")
    if path:
        with open(path, "w") as file:
            json.dump(_calls, file)


atexit.register(_write_log)


class TimeHelper:
    """Simulated time in ticks of dt, advanced only by sleep(), like pycrazyswarm's simulator."""

    def __init__(self, dt):
        self.t = 0.0
        self.dt = dt
        self.residual = 0.0

    def time(self):
        return self.t

    def sleep(self, duration):
        ticks = math.floor((duration + self.residual) / self.dt)
        self.residual += duration - ticks * self.dt
        self.t += ticks * self.dt

    def sleepForRate(self, rate):
        self.sleep(1.0 / rate)


class Crazyflie:
    def __init__(self, crazyflie_id, initial_position, time_helper):
        self.id = crazyflie_id
        self.initialPosition = list(initial_position)
        self._time = time_helper
        self._position = list(initial_position)

    def position(self):
        return list(self._position)

    def _log(self, name, **fields):
        _record(name, id=self.id, t=self._time.time(), **fields)

    def takeoff(self, targetHeight, duration, groupMask=0):
        self._log("takeoff", height=targetHeight, duration=duration)
        self._position[2] = targetHeight

    def goTo(self, goal, yaw, duration, relative=False, groupMask=0):
        self._log("goTo", goal=list(goal), duration=duration)
        self._position = list(goal)

    def land(self, targetHeight, duration, groupMask=0):
        self._log("land", height=targetHeight)
        self._position[2] = targetHeight

    def uploadTrajectory(self, trajectoryId, pieceOffset, trajectory):
        self._log("uploadTrajectory", trajectory_id=trajectoryId, piece_offset=pieceOffset,
                  pieces=len(trajectory.polynomials), duration=trajectory.duration)

    def startTrajectory(self, trajectoryId, timescale=1.0, reverse=False, relative=True, groupMask=0):
        self._log("startTrajectory", trajectory_id=trajectoryId, timescale=timescale,
                  relative=relative)

    def cmdFullState(self, pos, vel, acc, yaw, omega):
        self._log("cmdFullState", pos=list(pos), vel=list(vel), acc=list(acc))
        self._position = list(pos)

    def notifySetpointsStop(self, remainValidMillisecs=100, groupMask=0):
        self._log("notifySetpointsStop")


class CrazyflieServer:
    def __init__(self, time_helper, swarm_file):
        with open(swarm_file) as file:
            text = file.read()
        entries = re.findall(r"- id: (\d+)[^\n]*\n(?:  [^\n]*\n)*?  initialPosition: \[([^\]]*)\]", text)
        self.crazyflies = [Crazyflie(int(i), [float(v) for v in p.split(",")], time_helper)
                           for i, p in entries]
        self.crazyfliesById = {cf.id: cf for cf in self.crazyflies}


class Crazyswarm:
    def __init__(self, crazyflies_yaml=None, parent_parser=None, args=None):
        args = args or []
        dt = 0.1
        if "--dt" in args:
            dt = float(args[args.index("--dt") + 1])
        _record("Crazyswarm", sim="--sim" in args, dt=dt)
        self.timeHelper = TimeHelper(dt)
        self.allcfs = CrazyflieServer(self.timeHelper, os.environ["FAKE_CRAZYSWARM_YAML"])
