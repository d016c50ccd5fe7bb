import os
import sys

# The core is importable without a catkin build (pure Python under src/); iana_sim's core and the shared pty
# device (iana_pty_device) too.
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'src'))
sys.path.insert(1, os.path.join(HERE, '..', '..', 'iana_sim', 'src'))
sys.path.insert(2, os.path.join(HERE, '..', '..', 'iana_pty_device', 'src'))
