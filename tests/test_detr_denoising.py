"""DN-DETR's denoising queries: their noise, the attention mask that hides them, and their loss."""

from __future__ import annotations

import pytest
import torch

from agents.perception.detr.criterion import SetCriterion
from agents.perception.detr.denoising import attention_mask, make_denoising_queries
from agents.perception.detr.model import DETRHead


def _targets() -> list[dict[str, torch.Tensor]]:
    return [{"labels": torch.tensor([1, 5, 9]), "boxes": torch.tensor([[.3, .3, .1, .2], [.6, .5, .2, .2],
                                                                      [.8, .2, .1, .1]])},
            {"labels": torch.tensor([], dtype=torch.long), "boxes": torch.zeros(0, 4)},
            {"labels": torch.tensor([7]), "boxes": torch.tensor([[.5, .5, .3, .3]])}]


def test_denoising_queries_are_noised_copies_of_every_object_within_dn_detrs_bounds():
    torch.manual_seed(0)
    targets = _targets() * 20
    dn = make_denoising_queries(targets, groups=5, num_classes=22)
    assert dn.pad == 3 and dn.labels.shape == (60, 15) and dn.boxes.shape == (60, 15, 4)
    assert dn.valid.sum() == 5 * 4 * 20  # 4 objects in three images, five copies each
    assert torch.equal(dn.target_labels[0, :3], targets[0]["labels"]) and torch.equal(dn.target_labels[0, 3:6],
                                                                                     targets[0]["labels"])
    v = dn.valid
    t, b = dn.target_boxes[v], dn.boxes[v]
    assert ((b[:, :2] - t[:, :2]).abs() <= 0.4 * t[:, 2:] / 2 + 1e-6).all()
    ratio = b[:, 2:] / t[:, 2:]
    assert ((ratio >= 0.6 - 1e-6) & (ratio <= 1.4 + 1e-6)).all() and (ratio != 1).all()
    flipped = (dn.labels[v] != dn.target_labels[v]).float().mean()
    assert 0.1 < flipped < 0.3  # 0.2 of them are drawn again (a few land on their own class)
    assert make_denoising_queries(targets, groups=0, num_classes=22) is None
    assert make_denoising_queries([targets[1]], groups=5, num_classes=22) is None


def test_the_mask_hides_the_denoising_queries_from_the_matching_ones_and_the_groups_from_each_other():
    m = attention_mask(queries=4, groups=3, pad=2)
    assert m.shape == (10, 10)
    assert not m[:4, :4].any() and m[:4, 4:].all()  # matching: only each other
    assert not m[4:, :4].any()  # every denoising query sees the matching ones
    for g in range(3):
        rows = slice(4 + 2 * g, 6 + 2 * g)
        assert not m[rows, rows].any() and m[rows, 4:].sum() == 2 * 4  # its own group only
    plain_head = DETRHead(queries=4, d=64, heads=4, enc_layers=1, dec_layers=1, ffn=64)
    with pytest.raises(ValueError, match="denoising"):
        plain_head(torch.randn(1, 512, 7, 7), make_denoising_queries(_targets(), 1, 22))


def test_denoising_queries_leave_the_matching_outputs_as_they_are_and_learn_to_reconstruct():
    torch.manual_seed(0)
    net = DETRHead(queries=6, d=64, heads=4, enc_layers=1, dec_layers=2, ffn=128, dropout=0.0, denoising=True)
    maps, targets = torch.randn(3, 512, 7, 7), _targets()
    dn = make_denoising_queries(targets, groups=2, num_classes=22)
    plain, with_dn = net(maps), net(maps, dn)
    for k in ("logits", "boxes", "features", "all_logits"):
        assert torch.allclose(plain[k], with_dn[k], atol=1e-5), k
    assert with_dn["dn_logits"].shape == (2, 3, 2 * 3, 23) and "dn_logits" not in plain
    crit, opt = SetCriterion(22), torch.optim.AdamW(net.parameters(), lr=1e-3)
    first = None
    for _ in range(100):
        loss, terms = crit(net(maps, dn), targets, dn)
        first = first or dict(terms)
        opt.zero_grad()
        loss.backward()
        opt.step()
    noise_l1 = (dn.boxes - dn.target_boxes)[dn.valid].abs().sum() / dn.valid.sum()
    assert terms["dn_bbox"] < 0.5 * noise_l1  # closer to the objects than the noised boxes it was given
    assert terms["dn_ce"] < 0.5 * first["dn_ce"]
    assert net.label_embed.weight.grad is not None
