"""Layering of the workspace: core code never includes ROS.

Every package's core headers (include/<pkg>/, except include/<pkg>/ros/) and the sources of its
`<pkg>_core` library must not include a ROS header (ros/, tf2_ros/, rosbag/, message headers,
*_msgs/) nor a ROS glue header of the workspace (<pkg>/ros/...). The ROS glue lives in
include/<pkg>/ros/ (when other packages use it) or src/.
"""

import os
import re

import pytest

SRC = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
INCLUDE_RE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)
ROS_PREFIXES = ("ros/", "tf2_ros/", "tf2_geometry_msgs/", "rosbag/", "actionlib/", "image_transport/",
                "cv_bridge/", "pluginlib/", "nodelet/", "rosconsole/", "xmlrpcpp/", "XmlRpc")
MSG_RE = re.compile(r"^[a-z0-9_]+_(msgs|srvs)/")


def forbidden(include):
    if include.startswith(ROS_PREFIXES) or MSG_RE.match(include):
        return True
    parts = include.split("/")
    return len(parts) > 2 and parts[0].startswith("mbot_") and parts[1] == "ros"


def packages():
    return sorted(d for d in os.listdir(SRC) if os.path.isfile(os.path.join(SRC, d, "package.xml")))


def core_sources(pkg):
    """The sources listed in add_library(${PROJECT_NAME}_core ...) of the package's CMakeLists."""
    path = os.path.join(SRC, pkg, "CMakeLists.txt")
    if not os.path.exists(path):
        return []
    text = open(path).read()
    m = re.search(r"add_library\(\s*(?:\$\{PROJECT_NAME\}|%s)_core\b([^)]*)\)" % pkg, text)
    if not m:
        return []
    return [os.path.join(SRC, pkg, f) for f in m.group(1).split() if f.endswith((".cpp", ".cc", ".h"))]


def core_files(pkg):
    files = []
    inc = os.path.join(SRC, pkg, "include", pkg)
    for root, dirs, names in os.walk(inc):
        if root == inc and "ros" in dirs:
            dirs.remove("ros")  # the package's ROS glue headers
        files += [os.path.join(root, n) for n in names if n.endswith((".h", ".hpp"))]
    return files + core_sources(pkg)


def violations(path):
    text = open(path, errors="replace").read()
    return [inc for inc in INCLUDE_RE.findall(text) if forbidden(inc)]


def test_forbidden_includes_are_recognised():
    assert forbidden("ros/ros.h")
    assert forbidden("nav_msgs/OccupancyGrid.h")
    assert forbidden("tf2_ros/buffer.h")
    assert forbidden("mbot_common/ros/tf_lookup.h")
    assert not forbidden("mbot_common/pose2d.h")
    assert not forbidden("Eigen/Core")
    assert not forbidden("yaml-cpp/yaml.h")


def test_a_planted_violation_is_found(tmp_path):
    f = tmp_path / "bad.h"
    f.write_text('#pragma once\n#include <vector>\n  #  include "ros/console.h"\n')
    assert violations(str(f)) == ["ros/console.h"]


def test_every_c_plus_plus_package_has_a_core():
    cpp = [p for p in packages() if os.path.isdir(os.path.join(SRC, p, "include", p))]
    assert "mbot_common" in cpp
    for p in cpp:
        assert core_sources(p), "%s has core headers but no %s_core library" % (p, p)


@pytest.mark.parametrize("pkg", packages())
def test_core_includes_no_ros(pkg):
    bad = {}
    for f in core_files(pkg):
        v = violations(f)
        if v:
            bad[os.path.relpath(f, SRC)] = v
    assert not bad, "core files include ROS headers: %s" % bad
