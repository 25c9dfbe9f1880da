# The package's Python library, src/wheelchair_nav (catkin_python_setup in CMakeLists.txt): in the
# devel space beside the generated wheelchair_nav.msg, .srv and .cfg modules, installed with them
# to lib/python3/dist-packages/wheelchair_nav. Not for `pip install`: catkin runs it.
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=["wheelchair_nav"], package_dir={"": "src"}))
