"""What every trainer runs on, none of it learned: one module per concept.

``device`` (``--device auto|cpu|cuda``), ``precision`` (the bf16 autocast choice), ``threads``
(torch's CPU threads), ``nan_guard`` (:class:`~.nan_guard.NonFiniteLoss`), ``logs`` (TensorBoard
scalars and the long CSV), ``checkpoints`` (atomic writes, kinds, zoo references, the weights
hash) and ``run_folders`` (where a run's files go). SARPN pretraining, the DETR detector, navigation
training, evaluation and feature extraction all use them; nothing here imports the perception,
methods, train or evaluate packages (the ``agents`` layers contract of ``pyproject.toml``).
"""
