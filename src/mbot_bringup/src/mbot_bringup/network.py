"""ROS across two machines (the robot runs the master, a laptop runs rviz and teleop): the
environment each side needs, and a check of the classic misconfigurations.

- `environment(robot_host)`: ROS_MASTER_URI on the robot and ROS_IP = this machine's address
  on the route to it (the robot's own address when run on the robot). `mbot_env.sh` exports it.
- `check(...)`: problems, each with its fix: ROS_MASTER_URI unset or malformed, the master's
  host not resolvable or the master unreachable; ROS_IP unset, not an address of this machine
  or loopback while the master is elsewhere (the other side cannot connect back); ROS_HOSTNAME
  that resolves to loopback (Debian's 127.0.1.1); a registered node whose address does not
  resolve or cannot be reached from here (the other side's ROS_IP / hostname); clocks more
  than `max_clock_offset` apart (from message stamps of the other side).

No rospy here: the command (`mbot_check_network`) subscribes for the clock check and passes
the stamps in."""
import ipaddress
import socket
import subprocess
import xmlrpc.client
from urllib.parse import urlparse

DEFAULT_PORT = 11311


class Problem:
    """One misconfiguration: `what` went wrong, `fix` says what to do."""

    def __init__(self, what, fix):
        self.what, self.fix = what, fix

    def __str__(self):
        return "%s\n    fix: %s" % (self.what, self.fix)

    def __repr__(self):
        return "Problem(%r)" % self.what


def resolve(host):
    """IPv4 address of `host` (a name or a dotted address), or None."""
    try:
        return socket.gethostbyname(host)
    except (socket.gaierror, UnicodeError, OSError):
        return None


def is_loopback(addr):
    try:
        return ipaddress.ip_address(addr).is_loopback
    except ValueError:
        return False


def local_addresses():
    """The IPv4 addresses of this machine's interfaces (`ip -o -4 addr`), loopback included."""
    try:
        out = subprocess.run(["ip", "-o", "-4", "addr", "show"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                             universal_newlines=True, timeout=5).stdout
    except (OSError, subprocess.SubprocessError):
        return {"127.0.0.1"}
    addrs = set()
    for line in out.splitlines():
        parts = line.split()
        if "inet" in parts:
            addrs.add(parts[parts.index("inet") + 1].split("/")[0])
    return addrs or {"127.0.0.1"}


def route_source(addr):
    """This machine's source address on the route to `addr` (`ip route get`), or None."""
    try:
        out = subprocess.run(["ip", "-o", "route", "get", addr], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                             universal_newlines=True, timeout=5).stdout.split()
    except (OSError, subprocess.SubprocessError):
        return None
    return out[out.index("src") + 1] if "src" in out and out.index("src") + 1 < len(out) else None


def environment(robot_host, port=DEFAULT_PORT, addresses=None, source_for=route_source):
    """(variables, role, None) for a robot at `robot_host`, or (None, None, error).
    variables: ROS_MASTER_URI and ROS_IP (ROS_HOSTNAME is cleared: ROS_IP wins either way);
    role: "robot" when `robot_host` is this machine, else "laptop"."""
    if not robot_host:
        return None, None, "no robot host given (usage: source mbot_env.sh ROBOT_HOST)"
    addr = resolve(robot_host)
    if addr is None:
        return None, None, "the robot's host name %r does not resolve; give its IP address instead" % robot_host
    addresses = local_addresses() if addresses is None else addresses
    if addr in addresses and not is_loopback(addr):
        role, own = "robot", addr
    elif is_loopback(addr):
        return None, None, ("%s is this machine's loopback address: the laptop could not reach a master there; give "
                            "the robot's network address" % addr)
    else:
        role, own = "laptop", source_for(addr)
        if own is None:
            return None, None, "no route from this machine to the robot at %s" % addr
    return {"ROS_MASTER_URI": "http://%s:%d" % (addr, port), "ROS_IP": own, "ROS_HOSTNAME": ""}, role, None


def export_lines(variables):
    """Shell lines that set (or unset, for an empty value) each variable."""
    lines = []
    for k in sorted(variables):
        v = variables[k]
        lines.append("unset %s" % k if v == "" else "export %s=%s" % (k, v))
    return "\n".join(lines)


def tcp_reachable(host, port, timeout=2.0):
    try:
        with socket.create_connection((host, port), timeout=timeout):
            return True
    except OSError:
        return False


def master_nodes(master_uri, timeout=3.0):
    """{node name: its XML-RPC URI} from the master's system state, or raises OSError."""
    socket.setdefaulttimeout(timeout)
    try:
        master = xmlrpc.client.ServerProxy(master_uri)
        code, msg, state = master.getSystemState("/mbot_check_network")
        if code != 1:
            raise OSError("getSystemState: %s" % msg)
        names = set()
        for group in state:
            for _topic, nodes in group:
                names.update(nodes)
        uris = {}
        for n in sorted(names):
            code, _msg, uri = master.lookupNode("/mbot_check_network", n)
            if code == 1:
                uris[n] = uri
        return uris
    except (xmlrpc.client.Error, ConnectionError, socket.timeout) as e:
        raise OSError(str(e))
    finally:
        socket.setdefaulttimeout(None)


def check_environment(env, addresses=None):
    """Problems with this machine's ROS variables alone (no network): returns (problems,
    master_host, master_port); master_host None when ROS_MASTER_URI cannot be used."""
    problems = []
    addresses = local_addresses() if addresses is None else addresses
    uri = env.get("ROS_MASTER_URI", "")
    master_host, master_port, master_addr = None, None, None
    if not uri:
        problems.append(Problem("ROS_MASTER_URI is not set",
                                "source mbot_env.sh ROBOT_HOST (or export ROS_MASTER_URI=http://ROBOT_IP:11311)"))
    else:
        u = urlparse(uri)
        try:
            port = u.port
        except ValueError:
            port = None
        if u.scheme != "http" or not u.hostname:
            problems.append(Problem("ROS_MASTER_URI=%s is not http://HOST:PORT" % uri,
                                    "export ROS_MASTER_URI=http://ROBOT_IP:11311"))
        else:
            master_host, master_port = u.hostname, port or DEFAULT_PORT
            master_addr = resolve(master_host)
            if master_addr is None:
                problems.append(Problem("the master's host %r (ROS_MASTER_URI) does not resolve here" % master_host,
                                        "use the robot's IP address in ROS_MASTER_URI, or add it to /etc/hosts"))
                master_host = None
    remote_master = master_addr is not None and not is_loopback(master_addr) and master_addr not in addresses
    ros_ip, ros_hostname = env.get("ROS_IP", ""), env.get("ROS_HOSTNAME", "")
    if ros_ip:
        if ros_ip not in addresses:
            problems.append(Problem("ROS_IP=%s is not an address of this machine (it has %s)" %
                                    (ros_ip, ", ".join(sorted(addresses))),
                                    "export ROS_IP to this machine's address on the robot's network, or "
                                    "source mbot_env.sh ROBOT_HOST"))
        elif remote_master and is_loopback(ros_ip):
            problems.append(Problem("ROS_IP=%s is loopback but the master is on another machine (%s): nodes there "
                                    "cannot connect back" % (ros_ip, master_addr),
                                    "export ROS_IP to this machine's address on the robot's network"))
    elif ros_hostname:
        addr = resolve(ros_hostname)
        if addr is None:
            problems.append(Problem("ROS_HOSTNAME=%s does not resolve" % ros_hostname,
                                    "export ROS_IP=<this machine's address> instead"))
        elif remote_master and is_loopback(addr):
            problems.append(Problem("ROS_HOSTNAME=%s resolves to loopback %s: the other machine cannot connect back"
                                    % (ros_hostname, addr), "export ROS_IP=<this machine's address> instead"))
    elif remote_master:
        name = socket.gethostname()
        addr = resolve(name)
        why = ("resolves to loopback %s here (a common /etc/hosts default: Debian maps it to 127.0.1.1)" % addr if addr and is_loopback(addr)
               else "may not resolve on the other machine")
        problems.append(Problem("ROS_IP and ROS_HOSTNAME are unset, so nodes here advertise the host name %r, which %s"
                                % (name, why), "export ROS_IP=<this machine's address> (mbot_env.sh does)"))
    return problems, master_host, master_port


def check_master_and_nodes(master_host, master_port, timeout=2.0):
    """Problems reaching the master and each node registered with it (from this machine)."""
    if not tcp_reachable(master_host, master_port, timeout):
        return [Problem("no master at %s:%d (connection refused or timed out)" % (master_host, master_port),
                        "start roscore / robot.launch on the robot, check the address and that both machines are on "
                        "the same network")]
    try:
        nodes = master_nodes("http://%s:%d" % (master_host, master_port), timeout)
    except OSError as e:
        return [Problem("the master at %s:%d does not answer: %s" % (master_host, master_port, e),
                        "restart roscore on the robot")]
    problems = []
    for name, uri in sorted(nodes.items()):
        if name == "/mbot_check_network" or name.startswith("/mbot_check_network_"):
            continue
        u = urlparse(uri)
        if not u.hostname:
            continue
        addr = resolve(u.hostname)
        if addr is None:
            problems.append(Problem("node %s advertises the host %r, which does not resolve here" % (name, u.hostname),
                                    "on the machine running %s: export ROS_IP=<its address> (source mbot_env.sh) "
                                    "and restart it" % name))
        elif not tcp_reachable(addr, u.port or 80, timeout):
            problems.append(Problem("node %s at %s (%s) cannot be reached from here" % (name, uri, addr),
                                    "on the machine running %s: ROS_IP must be its address on this network; "
                                    "check firewalls" % name))
    return problems


def clock_offset(delays):
    """Estimate of (the other machine's clock - this one's) from `delays` = receive time here -
    the sender's stamp, for messages stamped when sent: the smallest delay is the offset plus the
    least latency, so -min(delays) bounds the offset from above (None without messages)."""
    return -min(delays) if delays else None


def check_clock(delays, max_offset=0.1, topic="/tf"):
    """A problem when the stamps of another machine's messages say its clock is more than
    `max_offset` seconds away from this one's."""
    off = clock_offset(delays)
    if off is None:
        return []
    if off > max_offset:
        return [Problem("the clocks differ: %s arrives stamped %.3f s in this machine's future" % (topic, off),
                        "synchronise the clocks (chrony / ntp on both machines, or `date -s` on the robot)")]
    # Late stamps: the other clock is behind, or the link is slow; either way more than the bound.
    if -off > max_offset:
        return [Problem("%s arrives %.3f s after its stamps at best: the other clock is behind or the link is slow"
                        % (topic, -off), "synchronise the clocks (chrony / ntp on both machines)")]
    return []
