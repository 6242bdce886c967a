"""Training: imitation (attention pretraining, DAgger) and A3C on lockstep environments, behind a worker interface.

:mod:`.rollout` (the worker side: lockstep envs, batched acting, the ``Worker`` interface a Ray
backend implements), :mod:`.a3c` (returns, loss, SharedAdam, the local Hogwild backend),
:mod:`.imitation`, :mod:`.checkpoint`, and :mod:`.run` (the ``train`` command).
"""
