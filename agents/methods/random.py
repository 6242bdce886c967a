"""The ``random`` method: uniform actions, Done included (the paper's Random row), with no network.

The agent is :class:`acrg_bullet.task.references.RandomAgent` (seeded; one stream serves all
environments of a vector env); it is re-exported here so that the methods registry names it.
"""

from __future__ import annotations

from acrg_bullet.task.references import RandomAgent

__all__ = ["RandomAgent"]
