#!/usr/bin/python3
"""A crash, as a fault for bench faults: at ~at s of sim time it kills ~node (default the
stack's nodelet manager) with SIGKILL, writes {"node", "pid", "killed_at"} (sim s) to ~report,
then watches for ~watch_s s of sim time and exits, which ends a launch that marks it required.
With ~node empty it kills nothing: the launch just ends at ~at + ~watch_s (a bench row that
only needs the fault and what follows it). What happened (the drive's commands, the chair's
motion) is for the bench to read from its own recording.
"""
import json
import os
import signal
import sys
import xmlrpc.client

import rosgraph
import rosnode
import rospy


def pid_of(node, caller):
    uri = rosnode.get_api_uri(rosgraph.Master(caller), node)
    if not uri:
        raise RuntimeError(f"{node} is not registered")
    code, message, pid = xmlrpc.client.ServerProxy(uri).getPid(caller)
    if code != 1:
        raise RuntimeError(f"{node}: getPid: {message}")
    return pid


def main():
    rospy.init_node("crash_node")
    node = rospy.get_param("~node", "/wheelchair_nav_manager")
    at = float(rospy.get_param("~at"))
    watch_s = float(rospy.get_param("~watch_s", 5.0))
    report = rospy.get_param("~report", "")
    while not rospy.is_shutdown() and rospy.get_rostime().to_sec() < at:
        rospy.sleep(0.01)
    if rospy.is_shutdown():
        return 1
    if not node:
        rospy.sleep(watch_s)
        return 0
    pid = pid_of(node, rospy.get_name())
    killed_at = rospy.get_rostime().to_sec()
    os.kill(pid, signal.SIGKILL)
    rospy.logwarn(f"crash_node: {node} (pid {pid}) killed at {killed_at:.3f} s (an injected crash)")
    if report:
        with open(report, "w") as out:
            json.dump({"node": node, "pid": pid, "killed_at": killed_at}, out)
    rospy.sleep(watch_s)
    return 0


if __name__ == "__main__":
    sys.exit(main())
