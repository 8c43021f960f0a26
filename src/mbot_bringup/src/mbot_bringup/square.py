"""Driving a square with a go-to-point controller (the odometry's score against ground truth is
mbot_common.start_aligned_error).

Pure Python (no rospy) so it can be tested without a roscore; the ROS node is
scripts/drive_square. Pose algebra and angle wrapping are mbot_common's.
"""
import math

from mbot_common import wrap_angle


class SquareDriver:
    """Turns in place towards the next corner, then drives straight to it.

    `command(x, y, theta, dt)` returns (v, w, done) for the current pose estimate. Speeds are
    ramped with `accel` [m/s^2] and `alpha` [rad/s^2] so the wheels do not slip more than they
    must. After the last corner the robot turns back to heading `final_heading`.
    """

    TURN, DRIVE, FINAL_TURN, DONE = range(4)

    def __init__(self, waypoints, speed=0.25, turn_rate=1.5, accel=0.5, alpha=3.0,
                 pos_tol=0.005, ang_tol=0.01, final_heading=0.0):
        if speed <= 0 or turn_rate <= 0 or accel <= 0 or alpha <= 0:
            raise ValueError("speed, turn_rate, accel and alpha must be > 0")
        self.waypoints = list(waypoints)
        self.speed, self.turn_rate = speed, turn_rate
        self.accel, self.alpha = accel, alpha
        self.pos_tol, self.ang_tol = pos_tol, ang_tol
        self.final_heading = final_heading
        self.index = 0
        self.state = self.TURN if self.waypoints else self.FINAL_TURN
        self.segment_start = (0.0, 0.0)
        self.v = 0.0
        self.w = 0.0

    @property
    def done(self):
        return self.state == self.DONE

    def _ramp(self, v_want, w_want, dt):
        dv = max(-self.accel * dt, min(self.accel * dt, v_want - self.v))
        dw = max(-self.alpha * dt, min(self.alpha * dt, w_want - self.w))
        self.v += dv
        self.w += dw
        return self.v, self.w

    def _turn_towards(self, heading_error, dt):
        # Proportional turn with a speed that can still stop in the remaining angle.
        w_stop = math.sqrt(2.0 * self.alpha * abs(heading_error))
        w = math.copysign(min(self.turn_rate, 4.0 * abs(heading_error), w_stop), heading_error)
        return self._ramp(0.0, w, dt)

    def command(self, x, y, theta, dt):
        if self.state == self.DONE:
            self.v = self.w = 0.0
            return 0.0, 0.0, True
        if self.state == self.FINAL_TURN:
            err = wrap_angle(self.final_heading - theta)
            if abs(err) < self.ang_tol and abs(self.w) < 0.2:
                self.state = self.DONE
                self.v = self.w = 0.0
                return 0.0, 0.0, True
            v, w = self._turn_towards(err, dt)
            return v, w, False

        tx, ty = self.waypoints[self.index]
        sx, sy = self.segment_start
        seg_heading = math.atan2(ty - sy, tx - sx)
        if self.state == self.TURN:
            err = wrap_angle(seg_heading - theta)
            if abs(err) < self.ang_tol and abs(self.w) < 0.2:
                self.state = self.DRIVE
                self.w = 0.0
            else:
                v, w = self._turn_towards(err, dt)
                return v, w, False

        # DRIVE: distance left along the segment, heading correction towards the corner.
        ux, uy = math.cos(seg_heading), math.sin(seg_heading)
        along = (tx - x) * ux + (ty - y) * uy
        if along <= self.pos_tol:
            self.segment_start = (tx, ty)
            self.index += 1
            self.state = self.TURN if self.index < len(self.waypoints) else self.FINAL_TURN
            self.v = 0.0
            return 0.0, 0.0, False
        cross = -(tx - x) * uy + (ty - y) * ux  # lateral offset of the corner, left positive
        heading_err = wrap_angle(seg_heading - theta) + math.atan2(cross, max(along, 0.2))
        v_stop = math.sqrt(2.0 * self.accel * along)
        v_want = min(self.speed, v_stop, 0.02 + 2.0 * along)
        w_want = max(-self.turn_rate, min(self.turn_rate, 3.0 * heading_err))
        v, w = self._ramp(v_want, w_want, dt)
        return v, w, False
