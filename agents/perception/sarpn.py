"""SARPN: the Structure-Aware Residual Pyramid Network (Chen, Chen and Zha, IJCAI 2019).

ACRG's ATDRG reads the target's depth from a pretrained SARPN (the ACRG paper, section III-C). The
network, as in Chen et al. (section 3, figure 2):

1. a ResNet encoder with five feature levels (``ResNet.levels``: 112, 56, 28, 14, 7 px at 224);
2. Adaptive Dense Feature Fusion (ADFF, their section 3.2): every level is resized to every output
   scale through an up-projection block (Laina et al., 3DV 2016), concatenated per scale and fused;
3. the Residual Pyramid Decoder (RPD, their section 3.1): a coarse depth at 7 x 7, then at every finer
   scale a residual predicted by a Residual Refinement Module (RRM) and added to the upsampled
   coarser depth; five outputs, coarsest to finest;
4. the loss of their section 3.3 at every scale (``sarpn_loss``).

Where ours differs from the released code (SENet154, 1280 ADFF channels, tens of GMACs), it is to fit
a CPU: a 1x1 lateral reduction of each level before the 25 up-projections, and narrower channels.
SARPN on ResNet18 at 224 px: 3.57 GMAC (ResNet18 1.81, ADFF 1.56, RPD 0.19) and 12.93M parameters
without the ImageNet fc (encoder 11.18M, ADFF + RPD 1.75M); see ``bench/speed/perception.py``.

Depth is in metres and positive: each scale's output is ``softplus(z)``, where ``z`` is the pyramid's
pre-activation that the residuals add to. Softplus is close to the identity above ~2 m, so the
decoder behaves like the released one (linear output) in the metre range while never going negative.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from agents.perception.backbone import ResNet


def _conv_bn_relu(c_in: int, c_out: int, k: int) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(c_in, c_out, k, padding=k // 2, bias=False), nn.BatchNorm2d(c_out),
                         nn.ReLU(inplace=True))


class UpProjection(nn.Module):
    """Laina et al.'s up-projection as SARPN uses it: resize, then two summed branches.

    Branch 1: 5x5 conv-BN-ReLU-3x3 conv-BN; branch 2: 5x5 conv-BN; output ReLU(branch1 + branch2).
    Both 5x5 convs read the same input, so they run as one conv with twice the outputs (``conv5``,
    ``bn5``: branch 1's channels first): the same function, about 1.5x faster on CPU at 16 channels.
    """

    def __init__(self, in_channels: int, out_channels: int) -> None:
        super().__init__()
        self.out_channels = out_channels
        self.conv5 = nn.Conv2d(in_channels, 2 * out_channels, 5, padding=2, bias=False)
        self.bn5 = nn.BatchNorm2d(2 * out_channels)
        self.conv3 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.bn3 = nn.BatchNorm2d(out_channels)

    def forward(self, x: Tensor, size: tuple[int, int]) -> Tensor:
        """[B, in, h, w] -> [B, out, *size] (bilinear resize, up or down, then the two branches)."""
        if tuple(x.shape[-2:]) != tuple(size):
            x = F.interpolate(x, size=size, mode="bilinear", align_corners=False)
        y = self.bn5(self.conv5(x))
        branch1 = self.bn3(self.conv3(F.relu(y[:, :self.out_channels])))
        branch2 = y[:, self.out_channels:]
        return F.relu(branch1 + branch2)


class AdaptiveDenseFeatureFusion(nn.Module):
    """ADFF (Chen et al., section 3.2): every encoder level to every scale, fused per scale.

    Each level is first reduced by a 1x1 lateral conv-BN-ReLU (ours, for CPU cost: without it the
    five 512-channel-to-112-px up-projections alone cost ~10 GMAC). At output scale s, each of the
    five lateral maps goes through its own ``UpProjection`` to ``adff_channels`` at s's size; the five
    are concatenated and fused by a 3x3 conv-BN-ReLU to ``fused_channels[s]``.

    Args:
        level_channels: channels of the five encoder levels, finest first (``ResNet.level_channels``).
        lateral_channels: width of each level after the lateral reduction.
        adff_channels: channels per level after each up-projection (five of them per scale).
        fused_channels: width of the fused map per scale, coarsest first (five numbers).
    """

    def __init__(self, level_channels: tuple[int, ...], lateral_channels: int, adff_channels: int,
                 fused_channels: tuple[int, ...]) -> None:
        super().__init__()
        n = len(level_channels)
        self.lateral = nn.ModuleList(_conv_bn_relu(c, lateral_channels, 1) for c in level_channels)
        # up[s][l]: level l (finest first) to scale s (coarsest first).
        self.up = nn.ModuleList(nn.ModuleList(UpProjection(lateral_channels, adff_channels) for _ in range(n))
                                for _ in range(n))
        self.fuse = nn.ModuleList(_conv_bn_relu(n * adff_channels, c, 3) for c in fused_channels)

    def forward(self, levels: list[Tensor], scales: int | None = None) -> list[Tensor]:
        """Five levels, finest first ([B, C_l, H_l, W_l]) -> five fused maps, coarsest first.

        The output scales are the levels' own sizes: at 224 input, 7, 14, 28, 56 and 112 px;
        output s is [B, fused_channels[s], H_s, W_s]. ``scales`` keeps only the coarsest that many
        (the finest scale is about 60 % of this module's cost).
        """
        lateral = [f(x) for f, x in zip(self.lateral, levels)]
        sizes = [tuple(x.shape[-2:]) for x in reversed(levels)][:scales]
        return [fuse(torch.cat([up(x, size) for up, x in zip(ups, lateral)], dim=1))
                for size, ups, fuse in zip(sizes, self.up, self.fuse)]


class RefineBlock(nn.Module):
    """The released SARPN's refinement of a one-channel map: z + conv(ReLU(BN(conv(ReLU(BN(conv(z))))))).

    The last conv starts at zero, so the block starts as the identity.
    """

    def __init__(self, width: int) -> None:
        super().__init__()
        self.body = nn.Sequential(_conv_bn_relu(1, width, 3), _conv_bn_relu(width, width, 3),
                                  nn.Conv2d(width, 1, 3, padding=1))
        nn.init.zeros_(self.body[-1].weight)
        nn.init.zeros_(self.body[-1].bias)

    def forward(self, z: Tensor) -> Tensor:
        """[B, 1, h, w] -> [B, 1, h, w]."""
        return z + self.body(z)


class ResidualRefinementModule(nn.Module):
    """RRM (Chen et al., section 3.1): a finer scale's residual from its fused features.

    Input: the scale's fused features and the upsampled coarser pre-activation (one more channel, so
    the residual can depend on what it corrects). Output: upsampled + residual, then ``RefineBlock``.
    The residual head's last conv starts at zero: at initialisation every scale repeats the coarse one.
    """

    def __init__(self, in_channels: int, width: int) -> None:
        super().__init__()
        self.residual = nn.Sequential(_conv_bn_relu(in_channels + 1, width, 3), nn.Conv2d(width, 1, 3, padding=1))
        nn.init.zeros_(self.residual[-1].weight)
        nn.init.zeros_(self.residual[-1].bias)
        self.refine = RefineBlock(max(width // 2, 4))

    def forward(self, fused: Tensor, coarser: Tensor) -> Tensor:
        """Fused features [B, C, h, w], coarser pre-activation [B, 1, h', w'] -> pre-activation [B, 1, h, w]."""
        up = F.interpolate(coarser, size=fused.shape[-2:], mode="bilinear", align_corners=False)
        return self.refine(up + self.residual(torch.cat([fused, up], dim=1)))


class ResidualPyramidDecoder(nn.Module):
    """RPD (Chen et al., section 3.1): coarse depth at the top, residuals at every finer scale.

    Args:
        fused_channels: channels of the five fused maps, coarsest first.
        init_depth: the depth in metres that every pixel starts at (the coarse head's bias).
    """

    def __init__(self, fused_channels: tuple[int, ...], init_depth: float = 2.5) -> None:
        super().__init__()
        c0 = fused_channels[0]
        self.coarse = nn.Sequential(_conv_bn_relu(c0, c0, 3), nn.Conv2d(c0, 1, 3, padding=1))
        nn.init.constant_(self.coarse[-1].bias, math.log(math.expm1(init_depth)))  # softplus^-1
        self.coarse_refine = RefineBlock(max(c0 // 2, 4))
        self.rrm = nn.ModuleList(ResidualRefinementModule(c, c) for c in fused_channels[1:])

    def forward(self, fused: list[Tensor]) -> list[Tensor]:
        """Five fused maps, coarsest first -> five depth maps [B, 1, H_s, W_s] in metres, coarsest first.

        Returned in float32 (softplus taken in float32 also under bf16 autocast).
        """
        z = self.coarse_refine(self.coarse(fused[0]))
        zs = [z]
        for rrm, f in zip(self.rrm, fused[1:]):
            z = rrm(f, z)
            zs.append(z)
        return [F.softplus(z.float()) for z in zs]


class SARPN(nn.Module):
    """SARPN on a ResNet encoder: five depth maps, coarsest first, and the encoder's levels.

    Args:
        encoder: the ResNet; ``SARPN.encoder`` is the same object the backbone features come from.
        lateral_channels: width of each level after ADFF's lateral reduction.
        adff_channels: channels per level after each ADFF up-projection (16 as the released code's finest).
        decoder_channels: fused width at the finest scale; it doubles per coarser scale (16, 32, ...
            256 at 7 x 7), as the released code halves from coarse to fine.
        init_depth: initial depth everywhere, in metres (pick near the train set's mean depth).
    """

    def __init__(self, encoder: ResNet, lateral_channels: int = 16, adff_channels: int = 16,
                 decoder_channels: int = 16, init_depth: float = 2.5) -> None:
        super().__init__()
        self.encoder = encoder
        n = len(encoder.level_channels)
        fused = tuple(decoder_channels * 2 ** (n - 1 - s) for s in range(n))
        self.adff = AdaptiveDenseFeatureFusion(encoder.level_channels, lateral_channels, adff_channels, fused)
        self.rpd = ResidualPyramidDecoder(fused, init_depth)

    def forward_with_levels(self, x: Tensor, scales: int | None = None) -> tuple[list[Tensor], list[Tensor]]:
        """One encoder pass for depth and features.

        Args:
            x: [B, 3, 224, 224] normalised images.
            scales: decode only the coarsest that many depth scales (None: all five); feature
                extraction stops at 56 x 56 (see agents/perception/extract.py).

        Returns:
            (depths, levels): depths as ``forward``; levels as ``ResNet.levels`` (layer3 is
            levels[3], [B, 256, 14, 14]; layer4 is levels[4], [B, 512, 7, 7] for ResNet18).
        """
        levels = self.encoder.levels(x)
        return self.rpd(self.adff(levels, scales)), levels

    def forward(self, x: Tensor) -> list[Tensor]:
        """[B, 3, 224, 224] -> five depth maps in metres, coarsest first.

        Shapes at 224: [B, 1, 7, 7], [B, 1, 14, 14], [B, 1, 28, 28], [B, 1, 56, 56], [B, 1, 112, 112]
        (the levels' sizes; the finest, depths[-1], is half the input side).
        """
        return self.forward_with_levels(x)[0]


SOBEL_X = torch.tensor([[-1.0, 0.0, 1.0], [-2.0, 0.0, 2.0], [-1.0, 0.0, 1.0]])


def sobel(depth: Tensor) -> tuple[Tensor, Tensor]:
    """Unnormalised Sobel gradients (as the released SARPN), valid part only.

    [B, 1, H, W] -> (gx, gy), each [B, 1, H-2, W-2]; a step of height h gives 4h.
    """
    k = SOBEL_X.to(depth)
    weight = torch.stack([k, k.t()]).unsqueeze(1)  # [2, 1, 3, 3]
    g = F.conv2d(depth, weight)
    return g[:, :1], g[:, 1:]


def resize_depth(gt: Tensor, valid: Tensor, size: tuple[int, int]) -> tuple[Tensor, Tensor]:
    """Ground truth at a coarser scale: the area average of its valid pixels.

    Args:
        gt: [B, 1, H, W] metres; valid: [B, 1, H, W] bool.
        size: the scale's (h, w).

    Returns:
        (gt [B, 1, h, w], valid [B, 1, h, w]): a coarse pixel is valid when any fine pixel under it
        is; its depth is the mean of those (adaptive average pooling of gt * valid over valid).
    """
    if tuple(gt.shape[-2:]) == tuple(size):
        return gt, valid
    v = valid.to(gt.dtype)
    weight = F.adaptive_avg_pool2d(v, size)
    mean = F.adaptive_avg_pool2d(gt * v, size) / weight.clamp_min(1e-12)
    return mean, weight > 0


def _masked_mean(x: Tensor, mask: Tensor) -> Tensor:
    # An empty mask (a 2 x 2 scale has no valid Sobel pixel) contributes 0 rather than NaN.
    return (x * mask).sum() / mask.sum().clamp_min(1)


def sarpn_loss(preds: list[Tensor], gt: Tensor, valid: Tensor | None = None) -> tuple[Tensor, dict[str, Tensor]]:
    """Chen et al.'s loss (section 3.3) at every scale, scales weighted equally (averaged).

    Per scale, over valid pixels: depth = mean log(|d - d*| + 0.5); grad = the same on the Sobel x
    gradient plus the same on the y gradient; normal = mean (1 - cos(n, n*)) with n = (-gx, -gy, 1).
    Gradient terms count only pixels whose 3 x 3 neighbourhood is valid. The minimum (pred == gt)
    is 3 * log(0.5) = -2.079 per scale, hence for the average: ``depth`` and each of grad's two
    terms at log(0.5), ``normal`` at 0.

    Args:
        preds: depth maps [B, 1, h, w] in metres, any order of scales (e.g. ``SARPN.forward``).
        gt: [B, 1, H, W] ground truth in metres, H >= every h; pixels <= 0 or non-finite are invalid.
        valid: optional [B, 1, H, W] bool mask, combined with gt > 0.

    Returns:
        (total, {"depth", "grad", "normal"}), each term averaged over the scales; all float32.
    """
    gt = gt.float()
    ok = torch.isfinite(gt) & (gt > 0)
    if valid is not None:
        ok &= valid.bool()
    gt = torch.where(ok, gt, torch.zeros_like(gt))
    terms = {"depth": gt.new_zeros(()), "grad": gt.new_zeros(()), "normal": gt.new_zeros(())}
    for pred in preds:
        pred = pred.float()
        g, v = resize_depth(gt, ok, tuple(pred.shape[-2:]))
        vf = v.float()
        terms["depth"] = terms["depth"] + _masked_mean(torch.log((pred - g).abs() + 0.5), vf)
        # Valid where the whole 3 x 3 window is valid (min-pool of the mask, no padding).
        vg = -F.max_pool2d(-vf, 3, stride=1) if min(pred.shape[-2:]) >= 3 else vf[..., :0, :0]
        if vg.numel() == 0:
            continue
        pgx, pgy = sobel(pred)
        ggx, ggy = sobel(g)
        terms["grad"] = terms["grad"] + _masked_mean(torch.log((pgx - ggx).abs() + 0.5), vg) \
            + _masked_mean(torch.log((pgy - ggy).abs() + 0.5), vg)
        ones = torch.ones_like(pgx)
        n_pred = torch.cat([-pgx, -pgy, ones], dim=1)
        n_gt = torch.cat([-ggx, -ggy, ones], dim=1)
        cos = F.cosine_similarity(n_pred, n_gt, dim=1, eps=1e-8).unsqueeze(1)
        terms["normal"] = terms["normal"] + _masked_mean(1 - cos, vg)
    terms = {k: t / len(preds) for k, t in terms.items()}
    return terms["depth"] + terms["grad"] + terms["normal"], terms
