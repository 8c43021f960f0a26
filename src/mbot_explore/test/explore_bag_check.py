#!/usr/bin/env python3
"""rostest checker of explore_bag.test: explore_node's frontiers and explored area while
bags/explore.bag (an exploration that ended COMPLETE) replays through mapping_node.

- Early in the run (the first `~early_s` seconds of bag time) the maze is unexplored: at least
  one frontier group of `~min_frontier_length` or more.
- Every frontier cell ever shown (`frontiers`, ns frontier_cells) lies on the true floor: within
  `~max_cell_off_floor` of a free cell of the true world (`/world/map`).
- The explorer's explored area (exploration_status, kept incrementally from the map updates)
  equals the known area of the last `map` within 1 %, and that map marks at least
  `~min_floor_coverage` of the true floor free (the recorded exploration was complete): the floor
  at least `~wall_margin` from the true walls (a 0.05 m map draws a wall up to a cell thicker).
- At the end (the recorded exploration was complete) no frontier group of `~min_frontier_length`
  or more is left: nothing the explorer would still drive to.
"""
import math
import sys
import time
import unittest
from collections import defaultdict

import numpy as np
import rospy
import rostest
from mbot_common import wait_until_quiet
from mbot_msgs.msg import ExplorationStatus
from nav_msgs.msg import OccupancyGrid, Odometry
from visualization_msgs.msg import MarkerArray


def erode(mask, r):
    """`mask` eroded by a (2r+1) x (2r+1) square: cells whose whole neighbourhood is in `mask`."""
    out = mask.copy()
    for axis in (0, 1):
        src = out.copy()
        for k in range(1, r + 1):
            for sh in (k, -k):
                shifted = np.roll(src, sh, axis=axis)
                # np.roll wraps around: cells shifted in from the far edge are outside.
                if sh > 0:
                    shifted[(slice(None),) * axis + (slice(0, sh),)] = False
                else:
                    shifted[(slice(None),) * axis + (slice(sh, None),)] = False
                out &= shifted
    return out


def frontier_groups(msg):
    """Frontier groups of one `frontiers` message: the cells of the frontier_cells CUBE_LIST
    grouped by colour (one colour per group), as lists of (x, y)."""
    groups = defaultdict(list)
    for m in msg.markers:
        if m.ns != "frontier_cells":
            continue
        for p, c in zip(m.points, m.colors):
            groups[(round(c.r, 4), round(c.g, 4), round(c.b, 4))].append((p.x, p.y))
    return list(groups.values())


class ExploreOnBag(unittest.TestCase):
    def setUp(self):
        self.early_s = rospy.get_param("~early_s", 20.0)
        self.min_len = rospy.get_param("~min_frontier_length", 0.3)
        self.max_off = rospy.get_param("~max_cell_off_floor", 0.05)
        self.min_coverage = rospy.get_param("~min_floor_coverage", 0.95)
        self.wall_margin = rospy.get_param("~wall_margin", 0.06)
        self.map = None
        self.world = None
        self.markers = []  # (bag time, groups)
        self.status = []  # (bag time, frontier_count, explored_area)
        self.gt_count = 0
        self.t0 = None
        rospy.Subscriber("world/map", OccupancyGrid, self.on_world)
        rospy.Subscriber("map", OccupancyGrid, lambda m: setattr(self, "map", m))
        rospy.Subscriber("frontiers", MarkerArray, self.on_markers)
        rospy.Subscriber("exploration_status", ExplorationStatus, self.on_status)
        rospy.Subscriber("ground_truth/odom", Odometry, self.on_gt)

    def on_world(self, m):
        data = np.array(m.data, dtype=np.int16).reshape(m.info.height, m.info.width)
        ys, xs = np.nonzero(data == 0)
        res = m.info.resolution
        self.floor = np.column_stack([m.info.origin.position.x + (xs + 0.5) * res,
                                      m.info.origin.position.y + (ys + 0.5) * res])
        ys, xs = np.nonzero(erode(data == 0, int(round(self.wall_margin / res))))
        self.open_floor = np.column_stack([m.info.origin.position.x + (xs + 0.5) * res,
                                           m.info.origin.position.y + (ys + 0.5) * res])
        self.world = m

    def on_gt(self, m):
        if self.t0 is None:
            self.t0 = m.header.stamp.to_sec()
        self.gt_count += 1

    def bag_time(self):
        return rospy.Time.now().to_sec() - self.t0 if self.t0 is not None else -1.0

    def on_markers(self, m):
        self.markers.append((self.bag_time(), frontier_groups(m)))

    def on_status(self, m):
        self.status.append((self.bag_time(), m.frontier_count, m.explored_area))

    def test_frontiers_on_a_recorded_exploration(self):
        end = time.monotonic() + 60.0
        while not rospy.is_shutdown() and (self.world is None or self.gt_count == 0):
            self.assertLess(time.monotonic(), end, "no world map or no bag")
            time.sleep(0.05)
        # Until the bag has ended: its ground truth silent for 2 s of wall time.
        wait_until_quiet(lambda: self.gt_count, 2.0, 110.0, rospy.is_shutdown, poll=0.05)
        time.sleep(1.0)
        self.assertGreater(len(self.markers), 5, "too few frontier markers")
        res = self.world.info.resolution

        def length(group):
            return len(group) * 0.05  # cells of the 0.05 m map along the frontier

        early = [g for t, gs in self.markers if 0.0 <= t <= self.early_s for g in gs if length(g) >= self.min_len]
        self.assertTrue(early, "no long frontier at the start of an exploration")
        worst = 0.0
        for _t, groups in self.markers[::3]:
            for g in groups:
                pts = np.array(g)
                for x, y in pts[:: max(1, len(pts) // 20)]:
                    d = math.sqrt(float(np.min((self.floor[:, 0] - x) ** 2 + (self.floor[:, 1] - y) ** 2)))
                    worst = max(worst, d)
        self.assertLessEqual(worst, self.max_off, "a frontier cell %.3f m off the true floor" % worst)
        final_area = self.status[-1][2]
        m = self.map
        grid = np.array(m.data, dtype=np.int16).reshape(m.info.height, m.info.width)
        map_area = float(np.count_nonzero(grid >= 0)) * m.info.resolution ** 2
        # The true floor cells (away from the walls) that the map marks free.
        ix = np.floor((self.open_floor[:, 0] - m.info.origin.position.x) / m.info.resolution).astype(int)
        iy = np.floor((self.open_floor[:, 1] - m.info.origin.position.y) / m.info.resolution).astype(int)
        inside = (ix >= 0) & (iy >= 0) & (ix < m.info.width) & (iy < m.info.height)
        free = np.zeros(len(ix), dtype=bool)
        v = grid[iy[inside], ix[inside]]
        free[inside] = (v >= 0) & (v < 50)
        coverage = float(np.mean(free))
        last_groups = self.markers[-1][1]
        long_left = [len(g) for g in last_groups if length(g) >= self.min_len]
        rospy.loginfo("explore_bag: %d marker sets, %d status messages; first long frontier at %.1f s; frontier cells "
                      "at most %.3f m off the floor (cell %.2f m); explored area %.3f m2, the map's known area %.3f m2; true floor "
                      "marked free %.4f; "
                      "at the end %d frontier groups (%s cells), %d of them >= %.2f m", len(self.markers),
                      len(self.status), min(t for t, gs in self.markers if gs) if any(gs for _t, gs in self.markers) else -1,
                      worst, res, final_area, map_area, coverage, len(last_groups),
                      [len(g) for g in last_groups], len(long_left), self.min_len)
        self.assertAlmostEqual(final_area, map_area, delta=0.01 * map_area)
        self.assertGreaterEqual(coverage, self.min_coverage)
        self.assertEqual(long_left, [], "frontiers left after a complete exploration")


if __name__ == "__main__":
    rospy.init_node("explore_bag_check")
    rostest.rosrun("mbot_explore", "explore_bag", ExploreOnBag, sys.argv)
