#!/usr/bin/env python3
"""rostest checker: the MBot panel in a real rviz under Xvfb, with a shipped config (~config).

Starts Xvfb on a free display and rviz -d ~config on it (rviz's output in ~log), publishes the
status topics the panel shows (as mcl_node: the test node's name in panel_rviz.test), and checks
 - every mbot_bringup/rviz/*.rviz (the directory of ~config) lists the panel, not collapsed,
 - the rviz plugin index (`rospack plugins --attrib=plugin rviz`) lists mbot_rviz,
 - rviz runs and its output has no load error for mbot_rviz/MBotPanel,
 - a screenshot (~screenshot, in the test results dir) shows the panel with the live values:
   tesseract OCR of the screen finds the panel's STOP ROBOT button, the battery voltage and the
   link's frame rate that this node publishes (values that appear nowhere else on the screen).
"""
import glob
import os
import re
import signal
import subprocess
import time
import unittest

import rospkg
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from mbot_msgs.msg import ExplorationStatus, ForkliftState, LocalizationStatus
from sensor_msgs.msg import BatteryState
import yaml

from mbot_rviz import screen

# What the panel must show, as OCR reads it (lower case, spaces squeezed); each is a regex.
EXPECTED = {
    "the stop button": r"stop robot",
    "the battery voltage (7.42 V)": r"7\.42 ?v",
    "the link's frame rate (187.5 frames/s)": r"187\.5 ?frames",
    "the MCL status": r"mcl: ?localized",
}
# rviz's PluginlibFactory error for a panel class it cannot load.
LOAD_ERROR = r"(?i)mbot_rviz/MBotPanel.*(failed|could not)"


def free_display():
    n = 160
    while os.path.exists("/tmp/.X11-unix/X%d" % n) or os.path.exists("/tmp/.X%d-lock" % n):
        n += 1
    return ":%d" % n


def results_dir():
    d = os.path.join(rospkg.get_test_results_dir(), "mbot_rviz")
    os.makedirs(d, exist_ok=True)
    return d


class PanelInRviz(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.config = rospy.get_param("~config")
        cls.dir = results_dir()
        cls.log_path = rospy.get_param("~log", os.path.join(cls.dir, "panel_rviz_rviz.log"))
        cls.shot = rospy.get_param("~screenshot", os.path.join(cls.dir, "panel_rviz.png"))
        cls.display = free_display()
        cls.xvfb = subprocess.Popen(["Xvfb", cls.display, "-screen", "0", "1280x900x24", "-nolisten", "tcp"],
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        sock = "/tmp/.X11-unix/X" + cls.display[1:]
        for _ in range(100):
            if os.path.exists(sock):
                break
            time.sleep(0.1)
        env = dict(os.environ, DISPLAY=cls.display, LIBGL_ALWAYS_SOFTWARE="1")
        env.pop("QT_QPA_PLATFORM", None)
        cls.log = open(cls.log_path, "w")
        # rviz in its own namespace-less node; __name so it does not clash with another rviz
        cls.rviz = subprocess.Popen(["rviz", "-d", cls.config, "__name:=panel_rviz_rviz"], env=env,
                                    stdout=cls.log, stderr=subprocess.STDOUT, start_new_session=True)
        cls.pubs = {
            "loc": rospy.Publisher("localization_status", LocalizationStatus, queue_size=1, latch=True),
            "expl": rospy.Publisher("exploration_status", ExplorationStatus, queue_size=1),
            "bat": rospy.Publisher("battery_state", BatteryState, queue_size=1),
            "diag": rospy.Publisher("/diagnostics", DiagnosticArray, queue_size=1),
            "fork": rospy.Publisher("forklift_state", ForkliftState, queue_size=1),
        }
        cls.timer = rospy.Timer(rospy.Duration(0.5), lambda _e: cls.publish())

    @classmethod
    def publish(cls):
        p = cls.pubs
        p["loc"].publish(LocalizationStatus(state=LocalizationStatus.LOCALIZED, state_name="localized",
                                            fit=0.83, particles=500))
        p["expl"].publish(ExplorationStatus(state=ExplorationStatus.IN_PROGRESS, frontier_count=4, explored_area=9.5))
        p["bat"].publish(BatteryState(voltage=7.42, percentage=float("nan")))
        link = DiagnosticStatus(level=DiagnosticStatus.OK, name="mbot_bridge_node: serial link", message="link up",
                                values=[KeyValue("connected", "true"), KeyValue("frames per second", "187.5"),
                                        KeyValue("rejected frames per second", "0.0")])
        p["diag"].publish(DiagnosticArray(status=[link]))
        p["fork"].publish(ForkliftState(state=ForkliftState.IDLE, height=0.0))

    @classmethod
    def tearDownClass(cls):
        cls.timer.shutdown()
        for proc in (cls.rviz, cls.xvfb):
            if proc.poll() is None:
                try:
                    os.killpg(proc.pid, signal.SIGTERM) if proc is cls.rviz else proc.terminate()
                    proc.wait(timeout=10)
                except (subprocess.TimeoutExpired, ProcessLookupError):
                    proc.kill()
        cls.log.close()

    def rviz_output(self):
        self.log.flush()
        with open(self.log_path) as f:
            return f.read()

    def test_0_every_shipped_config_has_the_panel(self):
        rviz_dir = os.path.dirname(self.config)
        configs = sorted(glob.glob(os.path.join(rviz_dir, "*.rviz")))
        self.assertGreater(len(configs), 1, rviz_dir)
        for path in configs:
            with open(path) as f:
                cfg = yaml.safe_load(f)
            names = [p.get("Name") for p in cfg.get("Panels", []) if p.get("Class") == "mbot_rviz/MBotPanel"]
            self.assertEqual(names, ["MBot"], "%s: one mbot_rviz/MBotPanel named MBot in Panels" % path)
            self.assertEqual(cfg["Window Geometry"].get("MBot"), {"collapsed": False}, path)

    def test_1_plugin_is_indexed(self):
        out = subprocess.run(["rospack", "plugins", "--attrib=plugin", "rviz"], capture_output=True, text=True,
                             timeout=30).stdout
        self.assertIn("mbot_rviz", out, "rospack plugins --attrib=plugin rviz:\n" + out)
        line = [l for l in out.splitlines() if l.startswith("mbot_rviz ")]
        self.assertTrue(line and os.path.exists(line[0].split()[1]), out)

    def test_2_panel_shows_live_values(self):
        deadline = time.time() + float(rospy.get_param("~timeout", 40.0))
        missing, text = list(EXPECTED), ""
        while time.time() < deadline:
            self.assertIsNone(self.rviz.poll(), "rviz exited:\n" + self.rviz_output()[-3000:])
            if re.search(LOAD_ERROR, self.rviz_output()):
                break  # no need to wait for a panel that cannot appear
            time.sleep(2.0)
            screen.screenshot(self.display, self.shot)
            text = screen.ocr(self.shot)
            missing = screen.missing(text, EXPECTED)
            if not missing:
                break
        out = self.rviz_output()
        rospy.loginfo("panel_rviz_check: screenshot %s; OCR: %s", self.shot, text[:600])
        self.assertNotRegex(out, LOAD_ERROR, "rviz could not load the panel:\n" + out)
        self.assertNotRegex(out, r"(?i)failed to load library.*mbot_rviz", out)
        self.assertFalse(missing, "the screenshot %s does not show %s; OCR read: %s" % (self.shot, missing, text))


if __name__ == "__main__":
    rospy.init_node("mcl_node")
    rostest.rosrun("mbot_rviz", "panel_rviz", PanelInRviz)
