#!/usr/bin/env python3
"""Test helper: forwards a bag's scans (played on ~input, default /scan_bag) to /scan the way odd
lasers and drivers deliver them: every other scan one beam shorter (360 and 359 beams mixed, the
last beam dropped and angle_max moved in), and every 5th scan with no-return (+Inf), max-range
(exactly range_max) and NaN readings spread over it. The node under test must map as well as
from the clean bag."""
import math

import rospy
from sensor_msgs.msg import LaserScan


def main():
    rospy.init_node("scan_mangler")
    pub = rospy.Publisher("/scan", LaserScan, queue_size=50)
    count = {"n": 0}

    def cb(msg):
        n = count["n"]
        count["n"] += 1
        ranges = list(msg.ranges)
        if n % 2 == 1 and len(ranges) > 2:
            ranges = ranges[:-1]
            msg.angle_max = msg.angle_min + (len(ranges) - 1) * msg.angle_increment
        if n % 5 == 0:
            for i in range(3, len(ranges), 37):
                ranges[i] = math.inf
            for i in range(11, len(ranges), 53):
                ranges[i] = msg.range_max
            for i in range(23, len(ranges), 71):
                ranges[i] = math.nan
        msg.ranges = ranges
        if msg.intensities:
            msg.intensities = list(msg.intensities)[: len(ranges)]
        pub.publish(msg)

    rospy.Subscriber(rospy.get_param("~input", "/scan_bag"), LaserScan, cb, queue_size=50)
    rospy.spin()


if __name__ == "__main__":
    main()
