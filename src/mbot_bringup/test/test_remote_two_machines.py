"""Robot + laptop on one machine: two network namespaces joined by a veth pair, each with its
own address, created and removed here (needs root and `ip netns`; skipped with the reason
otherwise).

- robot side: `sim.launch mode:=navigation` (the master, the simulator, MCL, planner) with the
  environment `mbot_env.sh ROBOT_ADDR` gives it there;
- laptop side (the environment `mbot_env.sh ROBOT_ADDR` gives it there): sees the map, tf
  (odom -> base_link >= 20 Hz) and the scans (>= 5 Hz) from the robot side, and a 2D Nav Goal
  it sends moves the simulated robot there (ground truth within 0.15 m);
- mbot_check_network on the laptop side: OK with that environment; a wrong ROS_IP, an unset
  ROS_IP, a wrong master port, and a node on the robot side advertising an address the laptop
  cannot reach are each reported, with exit code 1."""
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
WS = os.path.abspath(os.path.join(HERE, "..", "..", ".."))


def run(*cmd, check=True, **kw):
    return subprocess.run(list(cmd), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                          check=check, **kw)


def netns_supported():
    if os.geteuid() != 0:
        return "needs root (ip netns)"
    if shutil.which("ip") is None:
        return "no `ip` command (iproute2)"
    name = "mbot_probe_%d" % os.getpid()
    r = run("ip", "netns", "add", name, check=False)
    if r.returncode != 0:
        return "ip netns add failed: %s" % r.stdout.strip()
    try:
        # What the test needs besides: running a process in it, and a veth pair.
        for cmd in (["ip", "netns", "exec", name, "true"],
                    ["ip", "-n", name, "link", "add", "mbprobe0", "type", "veth", "peer", "name", "mbprobe1"]):
            r = run(*cmd, check=False)
            if r.returncode != 0:
                return "%s failed: %s" % (" ".join(cmd[:4]), r.stdout.strip())
    finally:
        run("ip", "netns", "del", name, check=False)
    return None


class Namespaces:
    def __init__(self):
        k = os.getpid() % 200 + 20
        self.robot, self.laptop = "mbot_robot_%d" % os.getpid(), "mbot_laptop_%d" % os.getpid()
        self.robot_ip, self.laptop_ip = "10.231.%d.1" % k, "10.231.%d.2" % k
        self.veth = ("mbr%d" % (os.getpid() % 100000), "mbl%d" % (os.getpid() % 100000))
        self.logs = tempfile.mkdtemp(prefix="mbot_remote_")

    def create(self):
        for ns in (self.robot, self.laptop):
            run("ip", "netns", "add", ns)
            run("ip", "-n", ns, "link", "set", "lo", "up")
        run("ip", "link", "add", self.veth[0], "type", "veth", "peer", "name", self.veth[1])
        for dev, ns, ip in ((self.veth[0], self.robot, self.robot_ip), (self.veth[1], self.laptop, self.laptop_ip)):
            run("ip", "link", "set", dev, "netns", ns)
            run("ip", "-n", ns, "addr", "add", ip + "/24", "dev", dev)
            run("ip", "-n", ns, "link", "set", dev, "up")

    def remove(self):
        for ns in (self.robot, self.laptop):
            run("ip", "netns", "del", ns, check=False)  # takes the veth pair with it
        shutil.rmtree(self.logs, ignore_errors=True)

    def env(self, ns, **override):
        """The environment in `ns` after `source mbot_env.sh ROBOT_IP` there."""
        script = "source %s/mbot_env.sh %s >/dev/null && env -0" % (WS, self.robot_ip)
        out = subprocess.run(["ip", "netns", "exec", ns, "bash", "-c", script], stdout=subprocess.PIPE,
                             check=True).stdout.decode()
        env = dict(kv.split("=", 1) for kv in out.split("\0") if "=" in kv)
        env.update(ROS_LOG_DIR=self.logs, ROS_HOME=self.logs, PATH="/usr/bin:/bin:" + env.get("PATH", ""))
        for k, v in override.items():
            if v is None:
                env.pop(k, None)
            else:
                env[k] = v
        return env

    def popen(self, ns, cmd, env, log):
        return subprocess.Popen(["ip", "netns", "exec", ns] + cmd, env=env, stdout=open(log, "w"),
                                stderr=subprocess.STDOUT, start_new_session=True)

    def call(self, ns, cmd, env, timeout=120):
        return subprocess.run(["ip", "netns", "exec", ns] + cmd, env=env, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, universal_newlines=True, timeout=timeout)


def stop(p, timeout=20.0):
    if p is None or p.poll() is not None:
        return
    os.killpg(p.pid, signal.SIGINT)
    try:
        p.wait(timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.wait(5)


@pytest.fixture(scope="module")
def two_machines():
    why = netns_supported()
    if why:
        pytest.skip("two-namespace test: " + why)
    ns = Namespaces()
    robot = None
    try:
        ns.create()
        renv = ns.env(ns.robot)
        assert renv["ROS_IP"] == ns.robot_ip and renv["ROS_MASTER_URI"] == "http://%s:11311" % ns.robot_ip
        robot = ns.popen(ns.robot, ["roslaunch", "mbot_bringup", "sim.launch", "mode:=navigation", "rviz:=false",
                                    "world:=maze", "speedup:=2.0"], renv, os.path.join(ns.logs, "robot.log"))
        lenv = ns.env(ns.laptop)
        assert lenv["ROS_IP"] == ns.laptop_ip and lenv["ROS_MASTER_URI"] == renv["ROS_MASTER_URI"]
        t0 = time.time()
        while time.time() - t0 < 60.0:
            if ns.call(ns.laptop, ["rosnode", "list"], lenv, timeout=10).stdout.count("/planner"):
                break
            time.sleep(1.0)
        yield ns, renv, lenv, robot
    finally:
        stop(robot)
        ns.remove()


def test_laptop_sees_the_robot_and_drives_it(two_machines):
    ns, _renv, lenv, robot = two_machines
    assert robot.poll() is None, "robot side died: " + open(os.path.join(ns.logs, "robot.log")).read()[-2000:]
    r = ns.call(ns.laptop, ["/usr/bin/python3", os.path.join(HERE, "remote_laptop_side.py"), "--goal", "1.2", "0.0"],
                lenv, timeout=150)
    out = json.loads(r.stdout.strip().splitlines()[-1])
    print("laptop side:", out)
    assert out["map_cells"] > 1000, out
    assert out["tf_rate"] >= 20.0, out
    assert out["scan_rate"] >= 5.0, out
    assert out["reached"], "the goal from the laptop was not reached: %s" % out


def check(ns, env):
    env = {k: v for k, v in env.items() if v is not None}  # None: unset
    r = ns.call(ns.laptop, ["rosrun", "mbot_bringup", "mbot_check_network", "--duration", "1"], env, timeout=60)
    print(r.stdout)
    return r


def test_check_network_ok_and_each_misconfiguration(two_machines):
    ns, renv, lenv, _robot = two_machines
    r = check(ns, lenv)
    assert r.returncode == 0 and "mbot_check_network: OK" in r.stdout, r.stdout
    r = check(ns, dict(lenv, ROS_IP="10.231.250.99"))
    assert r.returncode == 1 and "ROS_IP=10.231.250.99 is not an address of this machine" in r.stdout, r.stdout
    r = check(ns, dict(lenv, ROS_IP=None))
    assert r.returncode == 1 and "ROS_IP and ROS_HOSTNAME are unset" in r.stdout, r.stdout
    r = check(ns, dict(lenv, ROS_MASTER_URI="http://%s:11399" % ns.robot_ip))
    assert r.returncode == 1 and "no master at %s:11399" % ns.robot_ip in r.stdout, r.stdout
    # A node on the robot side whose ROS_IP is wrong (an address nobody has).
    junk = ns.popen(ns.robot, ["rostopic", "pub", "-r", "1", "/remote_test_junk", "std_msgs/Empty"],
                    dict(renv, ROS_IP="10.231.250.77"), os.path.join(ns.logs, "junk.log"))
    try:
        t0 = time.time()
        while time.time() - t0 < 20.0 and "/remote_test_junk" not in ns.call(ns.laptop, ["rostopic", "list"], lenv).stdout:
            time.sleep(0.5)
        r = check(ns, lenv)
    finally:
        stop(junk)
    assert r.returncode == 1 and "10.231.250.77" in r.stdout and "cannot be reached" in r.stdout, r.stdout
    assert r.stdout.count("  - ") == 1, r.stdout
