"""The ResNet backbone (He et al., CVPR 2016) with torchvision's parameter names, and its presence head.

The paper (section III-B) takes a ResNet18 feature map of 512 x 7 x 7 per observation, from frames
resized to 224 x 224. The module tree below mirrors ``torchvision.models.resnet`` name for name, so
a torchvision ResNet state dict loads with ``strict=True`` without torchvision installed (its ops do
not work with the CPU torch here). The same encoder serves SARPN (``agents.perception.sarpn``) and the
global features, so one encoder pass per state gives both.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F
from torch import Tensor, nn

from acrg_bullet.config import TARGET_CATEGORIES

BACKBONE_INPUT = 224
"""Side of the square backbone input in pixels (the paper resizes its 300 px frames to 224)."""

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)


def conv3x3(in_planes: int, out_planes: int, stride: int = 1) -> nn.Conv2d:
    return nn.Conv2d(in_planes, out_planes, kernel_size=3, stride=stride, padding=1, bias=False)


def conv1x1(in_planes: int, out_planes: int, stride: int = 1) -> nn.Conv2d:
    return nn.Conv2d(in_planes, out_planes, kernel_size=1, stride=stride, bias=False)


class BasicBlock(nn.Module):
    """Two 3x3 convolutions with an identity shortcut (ResNet18/34; He et al. 2016, section 3.3)."""

    expansion = 1

    def __init__(self, inplanes: int, planes: int, stride: int = 1, downsample: nn.Module | None = None) -> None:
        super().__init__()
        self.conv1 = conv3x3(inplanes, planes, stride)
        self.bn1 = nn.BatchNorm2d(planes)
        self.relu = nn.ReLU(inplace=True)
        self.conv2 = conv3x3(planes, planes)
        self.bn2 = nn.BatchNorm2d(planes)
        self.downsample = downsample

    def forward(self, x: Tensor) -> Tensor:
        """[B, inplanes, H, W] -> [B, planes, H/stride, W/stride]."""
        identity = x if self.downsample is None else self.downsample(x)
        out = self.relu(self.bn1(self.conv1(x)))
        out = self.bn2(self.conv2(out))
        return self.relu(out + identity)


class Bottleneck(nn.Module):
    """1x1 - 3x3 - 1x1 bottleneck with the stride on the 3x3, as torchvision's V1.5 (ResNet50)."""

    expansion = 4

    def __init__(self, inplanes: int, planes: int, stride: int = 1, downsample: nn.Module | None = None) -> None:
        super().__init__()
        self.conv1 = conv1x1(inplanes, planes)
        self.bn1 = nn.BatchNorm2d(planes)
        self.conv2 = conv3x3(planes, planes, stride)
        self.bn2 = nn.BatchNorm2d(planes)
        self.conv3 = conv1x1(planes, planes * self.expansion)
        self.bn3 = nn.BatchNorm2d(planes * self.expansion)
        self.relu = nn.ReLU(inplace=True)
        self.downsample = downsample

    def forward(self, x: Tensor) -> Tensor:
        """[B, inplanes, H, W] -> [B, 4 * planes, H/stride, W/stride]."""
        identity = x if self.downsample is None else self.downsample(x)
        out = self.relu(self.bn1(self.conv1(x)))
        out = self.relu(self.bn2(self.conv2(out)))
        out = self.bn3(self.conv3(out))
        return self.relu(out + identity)


class ResNet(nn.Module):
    """ResNet with torchvision's module names (conv1, bn1, relu, maxpool, layer1..4, avgpool, fc).

    Args:
        block: ``BasicBlock`` or ``Bottleneck``.
        layers: blocks per stage, e.g. (2, 2, 2, 2) for ResNet18.
        num_classes: width of ``fc``; kept at 1000 so that torchvision files load, unused here.
    """

    def __init__(self, block: type[BasicBlock | Bottleneck], layers: tuple[int, int, int, int],
                 num_classes: int = 1000) -> None:
        super().__init__()
        self.inplanes = 64
        self.conv1 = nn.Conv2d(3, 64, kernel_size=7, stride=2, padding=3, bias=False)
        self.bn1 = nn.BatchNorm2d(64)
        self.relu = nn.ReLU(inplace=True)
        self.maxpool = nn.MaxPool2d(kernel_size=3, stride=2, padding=1)
        self.layer1 = self._make_layer(block, 64, layers[0])
        self.layer2 = self._make_layer(block, 128, layers[1], stride=2)
        self.layer3 = self._make_layer(block, 256, layers[2], stride=2)
        self.layer4 = self._make_layer(block, 512, layers[3], stride=2)
        self.avgpool = nn.AdaptiveAvgPool2d((1, 1))
        self.fc = nn.Linear(512 * block.expansion, num_classes)
        self.expansion = block.expansion
        # torchvision's initialisation; nn.Linear keeps torch's default, as torchvision does.
        for m in self.modules():
            if isinstance(m, nn.Conv2d):
                nn.init.kaiming_normal_(m.weight, mode="fan_out", nonlinearity="relu")
            elif isinstance(m, nn.BatchNorm2d):
                nn.init.constant_(m.weight, 1)
                nn.init.constant_(m.bias, 0)

    def _make_layer(self, block: type[BasicBlock | Bottleneck], planes: int, blocks: int, stride: int = 1
                    ) -> nn.Sequential:
        downsample = None
        if stride != 1 or self.inplanes != planes * block.expansion:
            downsample = nn.Sequential(conv1x1(self.inplanes, planes * block.expansion, stride),
                                       nn.BatchNorm2d(planes * block.expansion))
        layers = [block(self.inplanes, planes, stride, downsample)]
        self.inplanes = planes * block.expansion
        layers += [block(self.inplanes, planes) for _ in range(1, blocks)]
        return nn.Sequential(*layers)

    @property
    def level_channels(self) -> tuple[int, int, int, int, int]:
        """Channels of the five ``levels``: (64, 64e, 128e, 256e, 512e), e = block expansion."""
        e = self.expansion
        return 64, 64 * e, 128 * e, 256 * e, 512 * e

    def levels(self, x: Tensor) -> list[Tensor]:
        """The five feature levels that SARPN fuses and that the feature store reads.

        Args:
            x: [B, 3, 224, 224] normalised images (see ``normalise``); other sizes give H/2 ... H/32.

        Returns:
            [stem [B, 64, 112, 112] = relu(bn1(conv1(x))) before the max-pool,
             layer1 [B, 64e, 56, 56], layer2 [B, 128e, 28, 28], layer3 [B, 256e, 14, 14],
             layer4 [B, 512e, 7, 7]], e = 1 for ResNet18/34 and 4 for ResNet50.
        """
        stem = self.relu(self.bn1(self.conv1(x)))
        l1 = self.layer1(self.maxpool(stem))
        l2 = self.layer2(l1)
        l3 = self.layer3(l2)
        return [stem, l1, l2, l3, self.layer4(l3)]

    def forward(self, x: Tensor) -> Tensor:
        """[B, 3, H, W] -> ImageNet logits [B, num_classes] (kept for torchvision parity)."""
        return self.fc(torch.flatten(self.avgpool(self.levels(x)[-1]), 1))


def resnet18(num_classes: int = 1000) -> ResNet:
    """ResNet18: 11,689,512 parameters with the 1000-way fc, as torchvision's."""
    return ResNet(BasicBlock, (2, 2, 2, 2), num_classes)


def resnet34(num_classes: int = 1000) -> ResNet:
    return ResNet(BasicBlock, (3, 4, 6, 3), num_classes)


def resnet50(num_classes: int = 1000) -> ResNet:
    return ResNet(Bottleneck, (3, 4, 6, 3), num_classes)


def normalise(rgb_uint8_bhwc: Tensor | np.ndarray, size: int = BACKBONE_INPUT) -> Tensor:
    """Frames as the backbone takes them: scaled to [0, 1], resized, ImageNet-normalised.

    The resize is bilinear with ``antialias=False`` (align_corners=False): from 300 px to 224 the
    factor is 1.34, where antialiasing changes little, and the plain kernel is what every torch
    backend has. Resizing and normalising commute (both are linear per channel).

    Args:
        rgb_uint8_bhwc: [B, H, W, 3] uint8 frames (a torch tensor or a numpy array).
        size: output side; ``BACKBONE_INPUT`` unless a test wants less.

    Returns:
        [B, 3, size, size] float32 on the input's device.
    """
    x = torch.as_tensor(rgb_uint8_bhwc)
    if x.ndim != 4 or x.shape[-1] != 3:
        raise ValueError(f"normalise expects [B, H, W, 3] frames, got shape {tuple(x.shape)}")
    if x.dtype != torch.uint8:
        raise ValueError(f"normalise expects uint8 frames in 0..255, got {x.dtype}")
    return normalise01(x.permute(0, 3, 1, 2).float().div_(255.0), size)


def normalise01(rgb01: Tensor, size: int = BACKBONE_INPUT) -> Tensor:
    """:func:`normalise` of float [B,3,H,W] frames already in 0..1 (after augmentation, say).

    The result is channels-last: with bf16 autocast that doubles CPU convolution speed
    (bench/speed/perception.py).
    """
    x = rgb01
    if x.shape[-2:] != (size, size):
        x = F.interpolate(x, size=(size, size), mode="bilinear", align_corners=False, antialias=False)
    mean = torch.tensor(IMAGENET_MEAN, device=x.device).view(1, 3, 1, 1)
    std = torch.tensor(IMAGENET_STD, device=x.device).view(1, 3, 1, 1)
    return ((x - mean) / std).contiguous(memory_format=torch.channels_last)


def load_backbone_weights(model: ResNet, path: str | Path) -> None:
    """Load a torchvision ResNet state dict file into ``model``, strictly.

    Accepts a plain state dict, or one under ``"state_dict"`` or ``"model"``; a ``"module."`` prefix
    (DataParallel) is dropped.

    Raises:
        FileNotFoundError: no such file.
        ValueError: not a torch file, no state dict inside, or keys / shapes that do not match,
            with the file and the missing / unexpected keys named.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"backbone weights {path}: no such file")
    try:
        obj = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # torch raises several types for a non-torch or truncated file
        raise ValueError(f"backbone weights {path}: not a readable torch file ({type(e).__name__}: {e})") from e
    for key in ("state_dict", "model"):
        if isinstance(obj, dict) and isinstance(obj.get(key), dict):
            obj = obj[key]
            break
    if not isinstance(obj, dict) or not all(isinstance(v, Tensor) for v in obj.values()):
        raise ValueError(f"backbone weights {path}: expected a state dict of tensors, got {type(obj).__name__}")
    load_backbone_state(model, {k.removeprefix("module."): v for k, v in obj.items()}, path)


def load_backbone_state(model: ResNet, state: dict[str, Tensor], path: str | Path) -> None:
    """Load torchvision-named ResNet ``state`` (from ``path``, named in errors) into ``model``, strictly."""
    expected = model.state_dict()
    missing = sorted(set(expected) - set(state))
    unexpected = sorted(set(state) - set(expected))
    if missing or unexpected:
        raise ValueError(
            f"backbone weights {path} do not match a torchvision-named {type(model).__name__} "
            f"({len(missing)} missing, {len(unexpected)} unexpected keys): missing {_few(missing)}; "
            f"unexpected {_few(unexpected)}. Is it a ResNet of another depth, or not a ResNet state dict?")
    wrong = [f"{k} {tuple(v.shape)} vs {tuple(expected[k].shape)}" for k, v in state.items()
             if v.shape != expected[k].shape]
    if wrong:
        raise ValueError(f"backbone weights {path}: shapes differ (file vs model): {_few(wrong)}")
    model.load_state_dict(state, strict=True)


def _few(items: list[str], n: int = 8) -> str:
    return "none" if not items else ", ".join(items[:n]) + (f", ... ({len(items) - n} more)" if len(items) > n else "")


class PresenceHead(nn.Module):
    """Multi-label presence of the target categories in view, from layer4 (pretraining only).

    Global average pool, then one linear layer to logits: the probe that makes the encoder know our
    scenes (issue 9, Backbone); train with ``binary_cross_entropy_with_logits``.

    Args:
        in_channels: layer4 channels, 512 * expansion.
        num_categories: outputs, one per ``TARGET_CATEGORIES`` entry in that order.
    """

    def __init__(self, in_channels: int = 512, num_categories: int = len(TARGET_CATEGORIES)) -> None:
        super().__init__()
        self.fc = nn.Linear(in_channels, num_categories)

    def forward(self, layer4: Tensor) -> Tensor:
        """[B, in_channels, h, w] -> logits [B, num_categories]."""
        return self.fc(layer4.mean(dim=(2, 3)))


def count_macs(model: nn.Module, *inputs: Tensor) -> int:
    """Multiply-accumulates of one forward pass: torch's FlopCounterMode FLOPs / 2.

    FlopCounterMode counts convolutions and matrix products (2 FLOPs per MAC); batch norm, ReLU
    and resizing are not counted, as in the usual MAC tables.
    """
    from torch.utils.flop_counter import FlopCounterMode

    with torch.no_grad(), FlopCounterMode(display=False) as counter:
        model(*inputs)
    return counter.get_total_flops() // 2
