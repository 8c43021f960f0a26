#!/usr/bin/env python3
"""rostest checker for an rviz view under Xvfb (rviz_xvfb): once `map` knows at least
~min_known_m2, waits ~settle s, takes a screenshot of the Xvfb display (xwd | convert, saved
as ~screenshot) and checks that the map is drawn: the map's quad (rviz's "map" colour scheme:
unknown cells blue-grey) is on the screen, and inside its bounding box there are free
(light grey) and occupied (black) pixels in about the proportion of the map's own free and
occupied cells, not a blank view, a black window or an error panel. With ~panel_text (a list
of regexes), tesseract OCR of the same screenshot must find each: the MBot panel (mbot_rviz)
showing live values from the run, e.g. slam_node's mode."""
import time
import unittest

import numpy as np
import rospy
import rostest
from nav_msgs.msg import OccupancyGrid

from mbot_rviz import screen

# rviz's "map" palette blended with alpha 0.9 over the background (48, 48, 48): free 0 -> 255,
# occupied 100 -> 0, unknown -> (112, 137, 134) (rviz/default_plugin/map_display.cpp).
def blend(rgb, alpha=0.9, bg=48):
    return np.array([alpha * c + (1 - alpha) * bg for c in rgb])


FREE, OCCUPIED, UNKNOWN = blend((255, 255, 255)), blend((0, 0, 0)), blend((112, 137, 134))


def near(img, colour, tol):
    return np.all(np.abs(img.astype(np.float32) - colour) <= tol, axis=2)


def screenshot(display, path):
    import cv2
    screen.screenshot(display, path)
    return cv2.imread(path)[:, :, ::-1]  # RGB


class RvizCheck(unittest.TestCase):
    def test_map_is_drawn(self):
        timeout = float(rospy.get_param("~timeout", 90.0))
        min_known = float(rospy.get_param("~min_known_m2", 2.0))
        settle = float(rospy.get_param("~settle", 5.0))
        path = rospy.get_param("~screenshot", "/tmp/rviz_check.png")
        state = {"map": None}
        rospy.Subscriber("map", OccupancyGrid, lambda m: state.__setitem__("map", m), queue_size=1)

        def known_m2():
            m = state["map"]
            if m is None:
                return 0.0
            d = np.asarray(m.data)
            return float((d >= 0).sum()) * m.info.resolution ** 2
        deadline = time.time() + timeout
        while time.time() < deadline and known_m2() < min_known:
            time.sleep(0.5)
        self.assertGreaterEqual(known_m2(), min_known, "the map never knew %.1f m^2" % min_known)
        while time.time() < deadline and not rospy.has_param("/rviz_xvfb/display"):
            time.sleep(0.2)
        display = rospy.get_param("/rviz_xvfb/display")
        time.sleep(settle)  # rviz draws the latest map a few times a second
        img = screenshot(display, path)
        rospy.loginfo("rviz_check: screenshot of %s in %s (%d x %d)", display, path, img.shape[1], img.shape[0])

        unknown = near(img, UNKNOWN, 14)
        self.assertGreater(unknown.sum(), 2000, "no map quad on the screen (no unknown-cell colour): %s" % path)
        ys, xs = np.nonzero(unknown)
        box = img[ys.min():ys.max() + 1, xs.min():xs.max() + 1]
        free_px = near(box, FREE, 14).sum()
        occ_px = near(box, OCCUPIED, 14).sum()
        d = np.asarray(state["map"].data)
        free_cells, occ_cells = int(((d >= 0) & (d < 50)).sum()), int((d >= 50).sum())
        rospy.loginfo("rviz_check: map box %d x %d px: free %d px, occupied %d px; map: %d free, %d occupied cells",
                      box.shape[1], box.shape[0], free_px, occ_px, free_cells, occ_cells)
        self.assertGreater(free_px, 0.02 * box.shape[0] * box.shape[1], "no free cells drawn: %s" % path)
        self.assertGreater(occ_px, 200, "no occupied cells drawn: %s" % path)
        ratio_px, ratio_cells = free_px / float(occ_px), free_cells / float(max(occ_cells, 1))
        self.assertTrue(ratio_cells / 4.0 < ratio_px < ratio_cells * 4.0,
                        "free / occupied drawn %.1f, in the map %.1f: %s" % (ratio_px, ratio_cells, path))
        expected = {p: p for p in rospy.get_param("~panel_text", [])}
        if expected:
            text = screen.ocr(path)
            missing = screen.missing(text, expected)
            self.assertFalse(missing, "the MBot panel in %s does not show %s; OCR read: %s" % (path, missing, text))


if __name__ == "__main__":
    rospy.init_node("rviz_check")
    rostest.rosrun("mbot_bringup", "rviz_check", RvizCheck)
