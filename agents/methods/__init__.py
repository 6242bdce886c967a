"""The navigation methods: Random, the reactive ``bc`` baseline, ORG, VTNet and ACRG (with its ablation variants).

Each is a visual representation over the per-state features of a feature store, followed by the
shared policy learner (:mod:`.policy`); each is wrapped as an :class:`acrg_bullet.task.agent.Agent`.
"""
