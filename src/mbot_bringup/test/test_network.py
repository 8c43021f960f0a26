"""mbot_bringup.network without a network: the environment mbot_env.sh sets on each side, the
checks of the ROS variables, the clock rule, and a master that is not there."""
import socket

from mbot_bringup import network

LOCAL = {"127.0.0.1", "192.168.1.20"}


def test_environment_on_the_laptop_and_on_the_robot():
    v, role, err = network.environment("192.168.1.50", addresses=LOCAL, source_for=lambda a: "192.168.1.20")
    assert err is None and role == "laptop"
    assert v == {"ROS_MASTER_URI": "http://192.168.1.50:11311", "ROS_IP": "192.168.1.20", "ROS_HOSTNAME": ""}
    v, role, err = network.environment("192.168.1.20", addresses=LOCAL, source_for=lambda a: None)
    assert err is None and role == "robot" and v["ROS_IP"] == "192.168.1.20"
    assert "export ROS_IP=192.168.1.20" in network.export_lines(v) and "unset ROS_HOSTNAME" in network.export_lines(v)


def test_environment_errors():
    assert "no robot host" in network.environment("", addresses=LOCAL)[2]
    assert "does not resolve" in network.environment("no-such-host.invalid", addresses=LOCAL)[2]
    assert "loopback" in network.environment("127.0.0.1", addresses=LOCAL)[2]
    assert "no route" in network.environment("10.9.9.9", addresses=LOCAL, source_for=lambda a: None)[2]


def whats(problems):
    return " | ".join(p.what for p in problems)


def test_check_environment():
    good = {"ROS_MASTER_URI": "http://192.168.1.50:11311", "ROS_IP": "192.168.1.20"}
    problems, host, port = network.check_environment(good, LOCAL)
    assert problems == [] and (host, port) == ("192.168.1.50", 11311)
    p, host, _ = network.check_environment({}, LOCAL)
    assert "ROS_MASTER_URI is not set" in whats(p) and host is None
    assert "is not http://HOST:PORT" in whats(network.check_environment({"ROS_MASTER_URI": "192.168.1.50"}, LOCAL)[0])
    p, host, _ = network.check_environment({"ROS_MASTER_URI": "http://no-such-host.invalid:11311", "ROS_IP": "192.168.1.20"},
                                           LOCAL)
    assert "does not resolve here" in whats(p) and host is None
    assert "not an address of this machine" in whats(network.check_environment(dict(good, ROS_IP="10.0.0.9"), LOCAL)[0])
    assert "is loopback but the master is on another machine" in whats(
        network.check_environment(dict(good, ROS_IP="127.0.0.1"), LOCAL)[0])
    p = network.check_environment({"ROS_MASTER_URI": good["ROS_MASTER_URI"]}, LOCAL)[0]
    assert "ROS_IP and ROS_HOSTNAME are unset" in whats(p)
    p = network.check_environment({"ROS_MASTER_URI": good["ROS_MASTER_URI"], "ROS_HOSTNAME": "localhost"}, LOCAL)[0]
    assert "resolves to loopback" in whats(p)
    # All on one machine: loopback and an unset ROS_IP are fine.
    assert network.check_environment({"ROS_MASTER_URI": "http://localhost:11311"}, LOCAL)[0] == []


def test_clock_rule():
    assert network.check_clock([]) == []
    assert network.check_clock([0.02, 0.01, 0.05]) == []  # 10 ms latency at best: in sync
    p = network.check_clock([-0.30, -0.25])  # stamps 0.3 s in the future
    assert p and "in this machine's future" in p[0].what
    p = network.check_clock([0.4, 0.5])  # 0.4 s late at best
    assert p and "after its stamps" in p[0].what
    assert abs(network.clock_offset([0.2, -0.05, 0.1]) - 0.05) < 1e-12


def test_no_master_on_a_closed_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()  # nobody listens there now
    p = network.check_master_and_nodes("127.0.0.1", port, timeout=1.0)
    assert len(p) == 1 and "no master at 127.0.0.1:%d" % port in p[0].what
