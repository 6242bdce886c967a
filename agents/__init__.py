"""acrg-bench agents: navigation agents (Random, ORG, VTNet, ACRG), perception pretraining and the A3C trainer.

This package imports :mod:`acrg_bullet`, never the reverse; its ``train`` and ``compare``
commands reach the ``acrg-bench`` CLI through the ``acrg_bench.commands`` entry-point group.
The models arrive with the issues that follow the simulator.
"""
