"""RoIAlign (He et al., Mask R-CNN) written with ``torch.nn.functional.grid_sample``.

torchvision's ``ops.roi_align`` fails with this project's CPU torch build (DEVELOPERS.md), so this
module reproduces its definition with torch's own ops:

* ``aligned=True`` shifts box corners by -0.5 px after scaling (pixel centres sit at +0.5);
  ``aligned=False`` keeps them and makes boxes at least 1 x 1 map cells;
* every output bin averages ``sampling_ratio ** 2`` bilinear samples at the centres of an even
  sub-grid of the bin;
* a sample more than one cell outside the map (``y < -1``, ``y > H``, ``x < -1``, ``x > W``)
  contributes 0; one closer is clamped to the map's edge.

:func:`roi_align` sends all boxes through one ``grid_sample`` call: the boxes of each batch image are
stacked along the grid's height, padded to the image with the most boxes. :func:`roi_align_mean`
gives the mean over a box's bins without sampling: bilinear interpolation, the clamp and the
out-of-map rule all act on each axis separately, so the mean of all ``oh * ow * sr^2`` samples is
``sum_yx ay[y] ax[x] F[:, y, x]`` with per-axis weight vectors ``ay`` ``[H]`` and ``ax`` ``[W]``, one
batched matrix product: for 480 RoIs on 32 maps of 256 x 14 x 14, one CPU thread, 1.7 ms
against 235 ms for ``roi_align(...).mean((2, 3))``, equal to 1e-6. Both are differentiable in ``features``.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F  # noqa: N812 (torch's usual alias)
from torch import Tensor


def _pair(size: int | tuple[int, int]) -> tuple[int, int]:
    if isinstance(size, int):
        return size, size
    oh, ow = size
    return int(oh), int(ow)


def _check(features: Tensor, boxes: Tensor, sampling_ratio: int) -> None:
    if features.dim() != 4:
        raise ValueError(f"features of shape {tuple(features.shape)}; expected [B, C, H, W]")
    if boxes.dim() != 2 or boxes.shape[1] != 5:
        raise ValueError(f"boxes of shape {tuple(boxes.shape)}; expected [K, 5] rows (batch index, x1, y1, x2, y2)")
    if sampling_ratio <= 0:
        raise ValueError(f"sampling_ratio {sampling_ratio}: adaptive sampling (torchvision's <= 0) varies the "
                         f"sample count per box and is not supported; pass a positive number")


def _samples(features: Tensor, boxes: Tensor, oh: int, ow: int, spatial_scale: float, sr: int,
             aligned: bool) -> tuple[Tensor, Tensor, Tensor, Tensor, Tensor]:
    """Per box its image index ``[K]``, sample coordinates ``ys [K, oh*sr]``, ``xs [K, ow*sr]`` in map
    cells (clamped to the map) and their in-map flags, all float64 (cheap: ``K x (gh + gw)`` numbers)."""
    n_batch, _, height, width = features.shape
    boxes = boxes.detach().to(device=features.device, dtype=torch.float64)
    batch = boxes[:, 0].round().long()
    if int(batch.min()) < 0 or int(batch.max()) >= n_batch:
        raise ValueError(f"box batch indices span {int(batch.min())}..{int(batch.max())}; features hold {n_batch} "
                         f"images (column 0 of boxes must index features' first dimension)")
    offset = 0.5 if aligned else 0.0
    x1, y1, x2, y2 = (boxes[:, 1:] * spatial_scale - offset).unbind(1)
    rw, rh = x2 - x1, y2 - y1
    if not aligned:  # torchvision's legacy rule: no box thinner than one cell
        rw, rh = rw.clamp(min=1.0), rh.clamp(min=1.0)
    # sample j of an axis sits at bin * (j + 0.5) / sr: bin j // sr, sub-sample j % sr
    ty = (torch.arange(oh * sr, device=boxes.device, dtype=torch.float64) + 0.5) / sr
    tx = (torch.arange(ow * sr, device=boxes.device, dtype=torch.float64) + 0.5) / sr
    ys = y1[:, None] + (rh / oh)[:, None] * ty
    xs = x1[:, None] + (rw / ow)[:, None] * tx
    in_y, in_x = (ys >= -1.0) & (ys <= height), (xs >= -1.0) & (xs <= width)
    return batch, ys.clamp(0, height - 1), xs.clamp(0, width - 1), in_y, in_x


def group_by_image(batch: Tensor) -> tuple[Tensor, Tensor, Tensor, int]:
    """Boxes grouped by image: images present ``[U]``, each box's group ``[K]`` and rank in it, largest group."""
    present, group = torch.unique(batch, return_inverse=True)
    counts = torch.bincount(group, minlength=present.numel())
    order = torch.argsort(group, stable=True)
    rank = torch.empty_like(group)
    rank[order] = torch.arange(len(group), device=group.device) - (torch.cumsum(counts, 0) - counts)[group[order]]
    return present, group, rank, int(counts.max())


def select_images(features: Tensor, present: Tensor) -> Tensor:
    """``features[present]``, without the copy when every image is present (the usual batch)."""
    if present.numel() == features.shape[0]:  # present is sorted and unique: it is arange(B)
        return features
    return features.index_select(0, present)  # 3x faster than advanced indexing on CPU


def roi_align(features: Tensor, boxes: Tensor, output_size: int | tuple[int, int], spatial_scale: float,
              sampling_ratio: int = 2, aligned: bool = True) -> Tensor:
    """Pool a fixed-size map inside each box, with torchvision's ``roi_align`` semantics.

    Args:
        features: float ``[B, C, H, W]`` feature maps.
        boxes: ``[K, 5]`` rows ``(batch index, x1, y1, x2, y2)`` in input-image pixels.
        output_size: ``oh`` or ``(oh, ow)`` bins per box.
        spatial_scale: map cells per input pixel (e.g. ``14 / 300`` for a 14 x 14 map of a 300 px frame).
        sampling_ratio: samples per bin along each axis (``sampling_ratio ** 2`` per bin). Must be
            positive: torchvision's adaptive mode (``<= 0``, a per-box sample count) is not supported.
        aligned: subtract 0.5 px from the scaled corners (the pixel-exact variant of Detectron2).

    Returns:
        ``[K, C, oh, ow]`` in ``features``' dtype and device (``[0, C, oh, ow]`` for no boxes).
    """
    _check(features, boxes, sampling_ratio)
    oh, ow = _pair(output_size)
    _, channels, height, width = features.shape
    if boxes.shape[0] == 0:
        return features.new_zeros((0, channels, oh, ow))
    sr = int(sampling_ratio)
    gh, gw = oh * sr, ow * sr
    batch, ys, xs, in_y, in_x = _samples(features, boxes, oh, ow, spatial_scale, sr, aligned)
    # The clamp is done above; grid_sample with zero padding and align_corners=False (so that
    # g = (2 * y + 1) / H - 1 addresses cell centres for any H, even 1) then sees in-map samples
    # only, and samples flagged out of the map are sent to -3, whose four neighbours are all outside.
    gy = torch.where(in_y, (2.0 * ys + 1.0) / height - 1.0, -3.0)  # [K, gh]
    gx = torch.where(in_x, (2.0 * xs + 1.0) / width - 1.0, -3.0)  # [K, gw]
    grid = torch.stack(torch.broadcast_tensors(gx[:, None, :], gy[:, :, None]), dim=-1)  # [K, gh, gw, 2]

    present, group, rank, kmax = group_by_image(batch)
    u = present.numel()
    stacked = grid.new_full((u, kmax, gh, gw, 2), -3.0)  # padding samples nothing
    stacked[group, rank] = grid
    samples = F.grid_sample(select_images(features, present), stacked.view(u, kmax * gh, gw, 2).to(features.dtype),
                            mode="bilinear", padding_mode="zeros", align_corners=False)  # [U, C, kmax*gh, gw]
    # each box's rows start at a multiple of gh = oh * sr, so sr x sr pooling never mixes boxes
    bins = F.avg_pool2d(samples, sr) if sr > 1 else samples  # [U, C, kmax*oh, ow]
    return bins.view(u, channels, kmax, oh, ow)[group, :, rank]  # [K, C, oh, ow]


def _axis_weights(coords: Tensor, inside: Tensor, size: int) -> Tensor:
    """``[K, n]`` clamped sample coordinates -> ``[K, size]`` mean bilinear weight of each cell."""
    low = coords.floor().long().clamp(max=size - 1)
    frac = torch.where(low >= size - 1, torch.zeros_like(coords), coords - low)  # at the last cell: all on it
    keep = inside.to(coords.dtype) / coords.shape[1]
    out = coords.new_zeros((coords.shape[0], size + 1))  # one spare column takes low + 1 at the last cell
    out.scatter_add_(1, low, (1.0 - frac) * keep)
    out.scatter_add_(1, low + 1, frac * keep)
    return out[:, :size]


def roi_align_mean(features: Tensor, boxes: Tensor, output_size: int | tuple[int, int], spatial_scale: float,
                   sampling_ratio: int = 2, aligned: bool = True) -> Tensor:
    """``roi_align(...).mean((2, 3))`` computed exactly, without sampling: one vector per box.

    Args:
        features: float ``[B, C, H, W]`` feature maps.
        boxes: ``[K, 5]`` rows ``(batch index, x1, y1, x2, y2)`` in input-image pixels.
        output_size: ``oh`` or ``(oh, ow)`` bins per box (they set where the samples fall).
        spatial_scale: map cells per input pixel.
        sampling_ratio: samples per bin along each axis, positive.
        aligned: subtract 0.5 px from the scaled corners.

    Returns:
        ``[K, C]`` in ``features``' dtype and device.
    """
    _check(features, boxes, sampling_ratio)
    oh, ow = _pair(output_size)
    _, channels, height, width = features.shape
    if boxes.shape[0] == 0:
        return features.new_zeros((0, channels))
    batch, ys, xs, in_y, in_x = _samples(features, boxes, oh, ow, spatial_scale, int(sampling_ratio), aligned)
    ay, ax = _axis_weights(ys, in_y, height), _axis_weights(xs, in_x, width)  # [K, H], [K, W]
    weights = (ay[:, :, None] * ax[:, None, :]).reshape(len(batch), height * width).to(features.dtype)
    present, group, rank, kmax = group_by_image(batch)
    stacked = weights.new_zeros((present.numel(), kmax, height * width))
    stacked[group, rank] = weights
    flat = select_images(features, present).reshape(present.numel(), channels, height * width)
    return torch.bmm(stacked, flat.transpose(1, 2))[group, rank]  # [K, C]
