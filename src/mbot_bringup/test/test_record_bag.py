"""scripts/record_bag.sh: the one recorder of the project's bags. Without ROS: an unknown or
missing bag name is refused with the usage (exit 2) before anything is started or deleted, and
every bag it knows is a row of bags/README.md."""
import os
import re
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "scripts", "record_bag.sh")
BAGS_README = os.path.join(HERE, "..", "..", "..", "bags", "README.md")


def run(*args, out_dir):
    return subprocess.run(["bash", SCRIPT, *args, str(out_dir)], capture_output=True, text=True, timeout=30)


def test_unknown_or_missing_name_is_refused_and_touches_nothing(tmp_path):
    keep = tmp_path / "bogus.bag"
    keep.write_text("x")
    for args in (("bogus",), ("",)):
        r = run(*args, out_dir=tmp_path)
        assert r.returncode == 2
        assert "usage:" in r.stderr and "maze_turns|corridor_loop|large_floor" in r.stderr
    assert keep.read_text() == "x"
    assert sorted(os.listdir(tmp_path)) == ["bogus.bag"]


def test_every_recorded_bag_is_documented():
    names = re.findall(r"^  (\w+)\)", open(SCRIPT).read(), re.M)
    assert sorted(names) == ["corridor_loop", "large_floor", "maze_turns"]
    readme = open(BAGS_README).read()
    for n in names:
        assert "| `%s.bag`" % n in readme, n
        assert "record_bag.sh %s`" % n in readme, n
