#!/usr/bin/env python3
"""rostest: world:=maze_gen with maze arguments through sim_core.launch. The node simulates the
generated maze, publishes it on ground_truth/map (latched, like every world) with the start
cell's centre at the origin, and the lidar sees its walls."""
import math
import os
import time
import unittest

import rospkg
import rospy
import rostest
import yaml
from nav_msgs.msg import OccupancyGrid, Odometry
from sensor_msgs.msg import LaserScan

NODE = "/mbot_sim"
CELLS, PITCH, THICKNESS = 4, 0.6, 0.05  # the launch arguments and sim.yaml's cell size / walls


def wait_for(buf, n, timeout):
    start = time.time()
    while len(buf) < n and time.time() - start < timeout:
        time.sleep(0.05)
    return len(buf) >= n


class MazeWorldTest(unittest.TestCase):
    def test_launch_arguments_reach_the_node(self):
        self.assertEqual(rospy.get_param(NODE + "/world"), "maze_gen")
        self.assertEqual(rospy.get_param(NODE + "/maze_seed"), 3)
        self.assertEqual(rospy.get_param(NODE + "/maze_cells"), CELLS)
        self.assertEqual(rospy.get_param(NODE + "/maze_start"), "middle")
        self.assertAlmostEqual(rospy.get_param(NODE + "/maze_loops"), 0.2)
        self.assertIs(rospy.get_param(NODE + "/unknown_is_wall"), False)
        # Arguments left empty keep config/sim.yaml's value (the default lives there).
        with open(os.path.join(rospkg.RosPack().get_path("mbot_sim"), "config", "sim.yaml")) as fh:
            sim = yaml.safe_load(fh)
        for key in ("maze_cells_y", "maze_cell_size", "maze_wall_thickness", "maze_rooms",
                    "maze_closed_rooms", "maze_boxed_start", "resolution"):
            self.assertEqual(rospy.get_param(NODE + "/" + key), sim[key], key)

    def test_ground_truth_map_is_the_generated_maze(self):
        maps = []
        rospy.Subscriber("ground_truth/map", OccupancyGrid, maps.append)
        self.assertTrue(wait_for(maps, 1, 30.0), "no ground_truth/map")
        m = maps[0]
        self.assertEqual(m.header.frame_id, "map")
        res = m.info.resolution
        self.assertAlmostEqual(res, 0.01, places=6)
        # 4 x 0.6 m between wall centre lines, + thickness, + 0.1 m margin each side (+ <= 4 cells).
        size = CELLS * PITCH + THICKNESS + 0.2
        self.assertAlmostEqual(m.info.width * res, size, delta=4 * res)
        self.assertAlmostEqual(m.info.height * res, size, delta=4 * res)
        # Middle start of 4 cells: cell 1; the west outer wall's centre line is 1.5 cells west.
        west = -1.5 * PITCH - THICKNESS / 2 - 0.1
        self.assertAlmostEqual(m.info.origin.position.x, west, delta=2 * res)
        self.assertAlmostEqual(m.info.origin.position.y, west, delta=2 * res)
        values = set(m.data)
        self.assertEqual(values, {0, 100})

        def cell(x, y):
            cx = int(math.floor((x - m.info.origin.position.x) / res))
            cy = int(math.floor((y - m.info.origin.position.y) / res))
            return m.data[cy * m.info.width + cx]

        # Every maze cell's centre is free; every wall centre line at the border is occupied.
        for i in range(CELLS):
            for j in range(CELLS):
                self.assertEqual(cell((i - 1) * PITCH, (j - 1) * PITCH), 0, (i, j))
        for k in range(CELLS):
            along = (k - 1) * PITCH
            self.assertEqual(cell(-1.5 * PITCH, along), 100)
            self.assertEqual(cell(2.5 * PITCH, along), 100)
            self.assertEqual(cell(along, -1.5 * PITCH), 100)
            self.assertEqual(cell(along, 2.5 * PITCH), 100)
        occupied = sum(1 for v in m.data if v == 100)
        # The outer wall alone is ~ 4 x 2.45 m x 0.05 m; a maze has inner walls too.
        self.assertGreater(occupied * res * res, 4 * 2.45 * 0.05 * 1.3)

    def test_robot_starts_at_the_origin_and_sees_the_walls(self):
        odom, scans = [], []
        rospy.Subscriber("ground_truth/odom", Odometry, odom.append)
        rospy.Subscriber("scan", LaserScan, scans.append)
        self.assertTrue(wait_for(odom, 1, 30.0))
        self.assertTrue(wait_for(scans, 3, 30.0))
        p = odom[0].pose.pose.position
        self.assertAlmostEqual(p.x, 0.0, delta=1e-6)
        self.assertAlmostEqual(p.y, 0.0, delta=1e-6)
        ranges = [r for r in scans[-1].ranges if math.isfinite(r)]
        self.assertGreater(len(ranges), 300)
        # Closed maze: nothing farther than the far corner of the outer wall.
        far = math.hypot(2.5 * PITCH, 2.5 * PITCH) + 0.05  # + range noise
        self.assertLess(max(ranges), far)
        self.assertGreater(min(ranges), 0.15)


if __name__ == "__main__":
    rospy.init_node("maze_world_check")
    rostest.rosrun("mbot_sim", "sim_maze", MazeWorldTest)
