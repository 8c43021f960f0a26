# Python module of this package: the firmware emulator used by the bridge's rostests.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=['mbot_firmware_emulator'], package_dir={'': 'src'}))
