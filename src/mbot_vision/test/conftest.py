"""The pytests import mbot_vision and mbot_common from the source tree, so they run without
sourcing devel/setup.bash (and test these sources even when it is sourced)."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
for d in (os.path.join(HERE, "..", "..", "mbot_common", "src"), os.path.join(HERE, "..", "src")):
    if os.path.isdir(d):
        sys.path.insert(0, os.path.normpath(d))
