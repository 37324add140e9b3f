"""A fake of Crazyswarm's uav_trajectory module for the bridge's tests: loadcsv() reads a CSV as
the real one does (line 1 skipped, then rows of a duration and 32 coefficients) and keeps the
pieces' count and total duration."""


class Trajectory:
    def __init__(self):
        self.polynomials = []
        self.duration = 0.0

    def loadcsv(self, filename):
        with open(filename) as file:
            rows = file.read().splitlines()[1:]
        for row in rows:
            values = [float(v) for v in row.split(",") if v.strip()]
            if len(values) < 33:
                raise ValueError("%s: a row of %d values, not 33" % (filename, len(values)))
            self.polynomials.append(values[1:33])
            self.duration += values[0]
        if len(self.polynomials) < 2:
            raise ValueError("%s: %d rows (loadcsv needs at least 2)" % (filename, len(self.polynomials)))
