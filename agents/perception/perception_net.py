"""The network ``pretrain`` trains and ``features`` runs: a depth model and/or a presence head on a ResNet encoder.

* ``sarpn``: SARPN (Chen et al. 2019) on a ResNet encoder, with a 22-way presence head on the same
  encoder's layer4 (issue 9: one run gives the depth network and the global features, and one
  encoder pass per state serves both at feature time);
* ``backbone``: the encoder and the presence head alone;
* ``small``: the FastDepth-class depth baseline.

With ``centres``, the object-centre head (:mod:`.centres`) reads the same encoder, at ``centre_stride``.
"""

from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from agents.perception.backbone import BACKBONE_INPUT, PresenceHead, ResNet, normalise01, resnet18, resnet34, resnet50
from agents.perception.centres import CentreHead
from agents.perception.depth_baselines import SmallDepthNet
from agents.perception.sarpn import SARPN

Tensors = list[torch.Tensor]
ENCODERS = {"resnet18": resnet18, "resnet34": resnet34, "resnet50": resnet50}
MODELS = ("sarpn", "backbone", "small")


class PerceptionNet(nn.Module):
    """What ``pretrain`` trains: a depth model and/or a presence head on a ResNet encoder.

    Args:
        model: ``sarpn`` | ``backbone`` | ``small``.
        encoder: ``resnet18`` | ``resnet34`` | ``resnet50`` (ignored by ``small``).
        centres: with the object-centre head (:class:`~.centres.CentreHead`).
        centre_stride: the head's map: 32 (layer4, the first head), 16 or 8 (a pyramid); 32 without a head.
        input_size: the side frames are resized to (:meth:`prepare`): 224 (ImageNet's), or e.g. 128, a mini
            frame at its own size, for a third of the cost; a multiple of 32.
    """

    # arch keys newer than the first checkpoints, as those were built
    ARCH_ADDED = {"centres": False, "centre_stride": 32, "input_size": BACKBONE_INPUT}

    def __init__(self, model: str = "sarpn", encoder: str = "resnet18", centres: bool = False,
                 centre_stride: int = 32, input_size: int = BACKBONE_INPUT):
        super().__init__()
        if model not in MODELS:
            raise ValueError(f"model {model!r}; expected one of {MODELS}")
        if encoder not in ENCODERS:
            raise ValueError(f"encoder {encoder!r}; expected one of {sorted(ENCODERS)}")
        self.model, self.encoder_name = model, encoder
        if centres and model == "small":
            raise ValueError("the object-centre head needs a ResNet encoder; model 'small' has none")
        centre_stride = centre_stride if centres else 32  # one arch for every run without a head
        if input_size < 32 or input_size % 32:
            raise ValueError(f"input_size {input_size}; expected a multiple of 32 (layer4 is input_size / 32)")
        self.input_size = input_size
        self.arch = {"model": model, "encoder": encoder if model != "small" else None, "centres": centres,
                     "centre_stride": centre_stride, "input_size": input_size}
        self.depth: nn.Module | None = None
        self.encoder: ResNet | None = None
        self.presence: PresenceHead | None = None
        self.centres: CentreHead | None = None
        if model == "small":
            self.depth = SmallDepthNet()
            return
        self.encoder = ENCODERS[encoder]()
        self.presence = PresenceHead(self.encoder.fc.in_features)
        if centres:
            self.centres = CentreHead(self.encoder.level_channels, stride=centre_stride)
        if model == "sarpn":
            self.depth = SARPN(self.encoder)

    def prepare(self, rgb01: torch.Tensor) -> torch.Tensor:
        """Frames float [B,3,S,S] in 0..1 -> the network's input: resized to ``input_size``, ImageNet-normalised."""
        return normalise01(rgb01, self.input_size)

    def forward(self, x: torch.Tensor, scales: int | None = None) -> tuple[Tensors | None, torch.Tensor | None,
                                                                           Tensors | None]:
        """Depths, presence logits and encoder levels of a normalised batch.

        Args:
            x: float [B,3,input_size,input_size], ImageNet-normalised (:meth:`prepare`).
            scales: SARPN decodes only its coarsest that many depth scales (None: all five).

        Returns:
            ``(depths, presence, levels)``: the depth outputs ([B,1,h,w] metres, coarsest to finest;
            None for ``backbone``), the presence logits [B,22] (None for ``small``) and the five
            encoder levels (None for ``small``).
        """
        if self.model == "small":
            return self.depth(x), None, None
        if self.model == "sarpn":
            depths, levels = self.depth.forward_with_levels(x, scales)
        else:
            depths, levels = None, self.encoder.levels(x)
        return depths, self.presence(levels[-1]), levels


def to_input(rgb: np.ndarray | torch.Tensor, device: torch.device) -> torch.Tensor:
    """uint8 [B,S,S,3] frames -> float [B,3,S,S] in 0..1 on ``device``."""
    t = torch.as_tensor(rgb, device=device)
    return t.permute(0, 3, 1, 2).float() / 255


def finest(depths: list[torch.Tensor], size: int) -> torch.Tensor:
    """The finest depth output, resized (bilinear) to the frame size: float [B,size,size]."""
    d = depths[-1].float()
    return F.interpolate(d, size=(size, size), mode="bilinear", align_corners=False)[:, 0]
