"""TUM trajectory files, as the evaluator writes them: 'timestamp tx ty tz qx qy qz qw' a line."""
import math


class TumFormatError(ValueError):
    """A malformed line of a TUM file; the message names the file and the line."""


def read_tum(path):
    """The (t, x, y, yaw) rows of a planar TUM trajectory file; '#' starts a comment."""
    rows = []
    with open(path) as f:
        for line_number, line in enumerate(f, 1):
            fields = line.split("#", 1)[0].split()
            if not fields:
                continue
            if len(fields) != 8:
                raise TumFormatError("%s:%d: expected 8 fields 'timestamp tx ty tz qx qy qz qw', got %d"
                                     % (path, line_number, len(fields)))
            try:
                t, x, y, _z, _qx, _qy, qz, qw = (float(v) for v in fields)
            except ValueError:
                raise TumFormatError("%s:%d: non-numeric field" % (path, line_number))
            rows.append((t, x, y, 2.0 * math.atan2(qz, qw)))
    return rows
