"""catkin's setup for the safe_teleop Python package (do not run directly)."""
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import find_packages, setup

# package_data: files the package reads beside its modules (found through __file__ there).
setup(**generate_distutils_setup(packages=find_packages("src"), package_dir={"": "src"},
                                 package_data={"safe_teleop_eval.grounding": ["data/*.json"]}))
