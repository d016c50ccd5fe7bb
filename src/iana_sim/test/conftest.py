import os
import sys

# The core is importable without a catkin build (pure Python under src/).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))
