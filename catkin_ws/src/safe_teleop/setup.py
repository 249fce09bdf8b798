"""catkin's setup for the safe_teleop Python package (do not run directly)."""
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["safe_teleop", "safe_teleop.commands",
                                           "safe_teleop.benchmarks", "safe_teleop.nodes"],
                                 package_dir={"": "src"}))
