import os
import sys

# pure Python under src/: importable without a catkin build
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))
