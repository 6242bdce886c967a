"""acrg-bench: an open 3D benchmark for object-goal visual navigation (simulator side).

Importing the package registers the Gymnasium environment ``acrg_bullet/ObjectNav-v0``.
"""

import gymnasium as _gym

__version__ = "0.1.0"

if "acrg_bullet/ObjectNav-v0" not in _gym.registry:
    _gym.register(id="acrg_bullet/ObjectNav-v0", entry_point="acrg_bullet.task.env:ObjectNavEnv")
