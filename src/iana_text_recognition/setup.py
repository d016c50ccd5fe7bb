from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=['iana_text_recognition'], package_dir={'': 'src'}))
