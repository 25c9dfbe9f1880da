#!/usr/bin/python3
"""Run by install_space_check.py inside the install space's environment: counts the ICP
odometry's increments for a wall-clock window and prints, as one JSON line, how many arrived
and where the wheelchair_nav message module was imported from (it must be the install prefix).

usage: install_space_listener.py SECONDS
"""
import json
import sys
import threading
import time

import rospy
import wheelchair_nav.msg
from wheelchair_nav.msg import IcpIncrement

TOPIC = "icp_odometry/increment"  # src/ros/localization/icp_odometry_nodelet.cpp's output


def main(seconds):
    count = [0]
    lock = threading.Lock()

    def on_increment(_msg):
        with lock:
            count[0] += 1

    rospy.init_node("install_space_listener", anonymous=True, disable_signals=True)
    rospy.Subscriber(TOPIC, IcpIncrement, on_increment, queue_size=100)
    # Wall time: the stack runs on the simulator's /clock.
    time.sleep(seconds)
    with lock:
        received = count[0]
    print(json.dumps({"topic": rospy.resolve_name(TOPIC), "increments": received,
                      "message_module": wheelchair_nav.msg.__file__}))
    rospy.signal_shutdown("window over")
    return 0


if __name__ == "__main__":
    sys.exit(main(float(sys.argv[1])))
