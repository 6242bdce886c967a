"""Perception: the ResNet18 backbone, SARPN depth, the depth baselines and the detectors.

Pretrained on the benchmark's own renders (``acrg-bench pretrain``); their per-state outputs are
written into feature stores (``acrg-bench features``), so that training never runs a CNN.
"""
