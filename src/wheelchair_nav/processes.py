"""Child processes as the leaders of process groups of their own (new sessions), so that ending
one ends everything it started (roslaunch's nodes, rviz's helpers)."""
import contextlib
import os
import signal
import subprocess


def start_group(cmd, log=None, **popen_args):
    """Popen(cmd) in a new session; with log (an open file), its stdout and stderr go there."""
    if log is not None:
        popen_args.update(stdout=log, stderr=subprocess.STDOUT)
    return subprocess.Popen(cmd, start_new_session=True, **popen_args)


def stop_group(proc, first_signal=signal.SIGINT, timeout_s=10.0):
    """Ends proc's process group: first_signal while proc runs (roslaunch shuts its nodes down on
    SIGINT), up to timeout_s for proc to exit, then SIGKILL to whatever is left of the group."""
    if proc.poll() is None:
        os.killpg(proc.pid, first_signal)
        try:
            proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            pass
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass  # the group ended with its leader
    proc.wait()


@contextlib.contextmanager
def process_group(cmd, log=None, first_signal=signal.SIGINT, timeout_s=10.0, **popen_args):
    """start_group(cmd, log) for the with block, stop_group at its end (also on an exception)."""
    proc = start_group(cmd, log, **popen_args)
    try:
        yield proc
    finally:
        stop_group(proc, first_signal, timeout_s)
