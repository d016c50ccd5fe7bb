from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=['iana_sim'], package_dir={'': 'src'},
                                 package_data={'iana_sim': ['worlds/*.yaml', 'worlds/maps/*']}))
