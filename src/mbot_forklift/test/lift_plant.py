#!/usr/bin/env python3
"""A stand-in for the lift link (bridge or simulator) in forklift_node's rostests: a first-order
DC lift on forklift/lift_pwm -> forklift/lift_encoder (0.1 m/s at duty 1, time constant 0.05 s,
dead band 0.03, 1e-5 m/tick, hard stops at 0 and 0.10 m), and a still robot on `odom`.

Faults on demand through private parameters read every cycle:
  ~jam_height (m, < 0 none): the lift cannot rise above it;
  ~refuse (bool): the link applies no duty and reports 0 (a bridge in firmware mode);
  ~silent (bool): no forklift/lift_encoder messages.
  ~camera (bool, default true): publish empty tag_detections at 10 Hz (a camera that sees no tag).
The true height is published on `lift_plant/height` (std_msgs/Float32)."""
import math

import rospy
from mbot_msgs.msg import AprilTagDetectionArray, LiftEncoder
from nav_msgs.msg import Odometry
from std_msgs.msg import Float32

RATE = 100.0
SPEED_PER_DUTY = 0.1
TAU = 0.05
DEAD_BAND = 0.03
M_PER_TICK = 1e-5
TOP = 0.10


class Plant:
    def __init__(self):
        self.height = rospy.get_param("~start_height", 0.03)
        self.speed = 0.0
        self.duty_cmd = 0.0
        self.cmd_time = None
        self.last_ticks = self.ticks()
        self.enc_pub = rospy.Publisher("forklift/lift_encoder", LiftEncoder, queue_size=10)
        self.odom_pub = rospy.Publisher("odom", Odometry, queue_size=10)
        self.height_pub = rospy.Publisher("lift_plant/height", Float32, queue_size=10)
        self.tags_pub = rospy.Publisher("tag_detections", AprilTagDetectionArray, queue_size=10)
        self.cycle = 0
        rospy.Subscriber("forklift/lift_pwm", Float32, self.on_pwm)

    def ticks(self):
        return int(math.floor(self.height / M_PER_TICK))

    def on_pwm(self, msg):
        if math.isfinite(msg.data):
            self.duty_cmd = max(-1.0, min(1.0, msg.data))
            self.cmd_time = rospy.get_time()

    def step(self, dt):
        refuse = rospy.get_param("~refuse", False)
        jam = rospy.get_param("~jam_height", -1.0)
        fresh = self.cmd_time is not None and rospy.get_time() - self.cmd_time < 0.5
        duty = self.duty_cmd if (fresh and not refuse) else 0.0
        drive = 0.0 if abs(duty) <= DEAD_BAND else math.copysign(abs(duty) - DEAD_BAND, duty)
        target = drive * SPEED_PER_DUTY
        self.speed += (target - self.speed) * min(1.0, dt / TAU)
        h = self.height + self.speed * dt
        top = TOP if jam < 0 else min(TOP, jam)
        if h <= 0.0 or h >= top:
            h = min(max(h, 0.0), top)
            self.speed = 0.0
        self.height = h
        return duty

    def run(self):
        rate = rospy.Rate(RATE)
        last = rospy.get_time()
        while not rospy.is_shutdown():
            now = rospy.get_time()
            dt = max(1e-4, now - last)
            last = now
            duty = self.step(dt)
            stamp = rospy.Time.now()
            if not rospy.get_param("~silent", False):
                m = LiftEncoder()
                m.header.stamp = stamp
                t = self.ticks()
                m.ticks = t
                m.delta_ticks = t - self.last_ticks
                m.delta_time = dt
                m.duty = duty
                self.last_ticks = t
                self.enc_pub.publish(m)
            o = Odometry()
            o.header.stamp = stamp
            o.header.frame_id = "odom"
            o.child_frame_id = "base_link"
            o.pose.pose.orientation.w = 1.0
            self.odom_pub.publish(o)
            self.height_pub.publish(Float32(self.height))
            self.cycle += 1
            if self.cycle % 10 == 0 and rospy.get_param("~camera", True):
                tags = AprilTagDetectionArray()
                tags.header.stamp = stamp
                tags.header.frame_id = "camera_optical"
                self.tags_pub.publish(tags)
            try:
                rate.sleep()
            except rospy.ROSInterruptException:
                break


if __name__ == "__main__":
    rospy.init_node("lift_plant")
    Plant().run()
