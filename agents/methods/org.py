"""ORG: the object relation graph of Du et al. 2020 ("Learning Object Relation Graph and Tentative Policy").

One node per target category (22): its detection's appearance ``X`` (512-d) and ``[box, score,
indicator]`` (6). A learned adjacency ``A`` (22 x 22) is computed from the nodes' 6-d locations
and ``A^T X`` propagates appearance between categories; the graph's 22 x 7 x 7 output is stacked
with the image map and a tiled previous-action embedding and squeezed to 64 x 7 x 7 (3136 inputs
to the shared policy). Shapes and layer sizes follow the public code's ``GraphModel`` with the four
adjacency layers of its ``MetaMemoryGraphModel``, which is what the ACRG paper's complexity table
counts (graph 74,931 parameters, other 39,110); see ``docs/methods/org.md``.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from agents.methods.base import Observations, Visual
from agents.methods.policy import N_ACTIONS, weights_init
from agents.perception.detect import BOX_FRAME, N_CATEGORIES, ORG_BOX, ORG_FEATURE, ORG_SCORE

RELU_GAIN = nn.init.calculate_gain("relu")


class LearnedAdjacency(nn.Module):
    """``A = ReLU(L_k ... ReLU(L_1 ReLU(W info)^T))``: the relation between every pair of categories.

    Args:
        n_nodes: graph nodes (categories), 22.
        info_dim: per-node location input ``[box 4, score, indicator]``, 6.
        depth: ``Linear(n_nodes, n_nodes)`` layers after the transpose (4 as the paper counts, 1 in
            the public ``GraphModel``).
    """

    def __init__(self, n_nodes: int = N_CATEGORIES, info_dim: int = 6, depth: int = 4):
        super().__init__()
        self.embed = nn.Linear(info_dim, n_nodes)
        self.layers = nn.ModuleList(nn.Linear(n_nodes, n_nodes) for _ in range(depth))

    def forward(self, info: torch.Tensor) -> torch.Tensor:
        """``info`` [N, 22, 6] -> ``A`` [N, 22, 22]."""
        a = F.relu(self.embed(info)).transpose(1, 2)  # [N, 22 hidden, 22 nodes]: the next layers mix nodes
        for layer in self.layers:
            a = F.relu(layer(a))
        return a


class RelationGraph(nn.Module):
    """ORG's graph: ``X' = A^T X``, then ``[X', info]`` -> a 7 x 7 map per node.

    Args:
        n_nodes: graph nodes (categories), 22.
        appearance_dim: node appearance feature ``X``, 512.
        info_dim: node location ``[box, score, indicator]``, 6.
        hidden: hidden width of the node embedding, 128.
        map_size: side of each node's output map, 7 (49 values).
        depth: adjacency layers after the transpose (see :class:`LearnedAdjacency`).
    """

    def __init__(self, n_nodes: int = N_CATEGORIES, appearance_dim: int = 512, info_dim: int = 6,
                 hidden: int = 128, map_size: int = 7, depth: int = 4):
        super().__init__()
        self.map_size = map_size
        self.adjacency = LearnedAdjacency(n_nodes, info_dim, depth)
        self.node_embedding = nn.Sequential(
            nn.Linear(appearance_dim + info_dim, hidden), nn.ReLU(),
            nn.Linear(hidden, map_size * map_size), nn.ReLU())

    def forward(self, appearance: torch.Tensor, info: torch.Tensor) -> torch.Tensor:
        """``appearance`` [N, 22, 512], ``info`` [N, 22, 6] -> node maps [N, 22, 7, 7]."""
        a = self.adjacency(info)
        x = a.transpose(1, 2) @ appearance  # A^T X, the public code's mm(X^T, A)^T
        z = self.node_embedding(torch.cat([x, info], dim=-1))
        return z.reshape(*z.shape[:2], self.map_size, self.map_size)


def org_nodes(rows: torch.Tensor, target: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """ORG rows and target category -> the graph's node appearance and node info.

    Args:
        rows: [N, 22, 517] ORG rows (row ``c - 1`` for category ``c``; zeros where absent).
        target: long [N], index into ``TARGET_CATEGORIES`` (= the target's row).

    Returns:
        ``appearance`` [N, 22, 512] and ``info`` [N, 22, 6] = ``[box / 300 (x1 y1 x2 y2), score,
        indicator]`` with ``indicator`` 1 on the target's row (also when it is not detected).
    """
    indicator = F.one_hot(target.long(), rows.shape[1]).to(rows.dtype).unsqueeze(-1)
    info = torch.cat([rows[..., ORG_BOX] / BOX_FRAME, rows[..., ORG_SCORE:ORG_SCORE + 1], indicator], dim=-1)
    return rows[..., ORG_FEATURE], info


class ORGVisual(Visual):
    """ORG's visual representation: graph maps, image map and action map, fused by a 1 x 1 conv.

    Channels into the fusion: 64 (image) + 22 (graph) + 10 (action) = 96 -> 64; flattened 64 x 7 x 7.

    Args:
        n_categories: graph nodes, 22.
        resnet_channels: channels of the backbone map, 512.
        image_channels: the image map's channels after its 1 x 1 conv, 64.
        action_dim: width of the tiled previous-action embedding, 10 (the public code's).
        out_channels: channels after the fusion, 64.
        graph_depth: adjacency layers (see :class:`LearnedAdjacency`).
        dropout: dropout on the image map and the fused map (the public code's ``dropout_rate``, 0).
        min_score: a category's row scoring under it reads as absent (zeros, as the store writes an absent
            category): variant ``score-0.3``, a learned detector's operating point; 0 keeps every stored row.
    """

    observations = ("resnet", "org")
    output_dim = 3136

    def __init__(self, n_categories: int = N_CATEGORIES, resnet_channels: int = 512, image_channels: int = 64,
                 action_dim: int = 10, out_channels: int = 64, graph_depth: int = 4, dropout: float = 0.0,
                 min_score: float = 0.0):
        super().__init__()
        self.min_score = float(min_score)
        self.graph = RelationGraph(n_categories, depth=graph_depth)
        self.image = nn.Conv2d(resnet_channels, image_channels, 1)
        self.embed_action = nn.Linear(N_ACTIONS, action_dim)
        self.fuse = nn.Conv2d(image_channels + n_categories + action_dim, out_channels, 1)
        self.dropout = nn.Dropout(dropout)
        self.output_dim = out_channels * 7 * 7
        self.reset_parameters()

    def reset_parameters(self) -> None:
        """The public code's init: fan-based uniform weights, zero biases; the image conv scaled by the ReLU gain."""
        self.apply(weights_init)
        with torch.no_grad():
            self.image.weight.mul_(RELU_GAIN)

    def forward(self, obs: Observations, prev_action: torch.Tensor) -> torch.Tensor:
        """``resnet`` [N,512,7,7], ``org`` [N,22,517], ``target`` [N], ``prev_action`` [N,6] -> [N, 3136]."""
        rows = obs["org"]
        if self.min_score > 0:  # an absent category's row is zeros in the store
            rows = rows * (rows[..., ORG_SCORE:ORG_SCORE + 1] >= self.min_score).to(rows.dtype)
        appearance, info = org_nodes(rows, obs["target"])
        graph = self.graph(appearance, info)  # [N, 22, 7, 7]
        image = self.dropout(F.relu(self.image(obs["resnet"])))  # [N, 64, 7, 7]
        h, w = image.shape[-2:]
        action = F.relu(self.embed_action(prev_action))[..., None, None].expand(-1, -1, h, w)  # [N, 10, 7, 7]
        x = F.relu(self.fuse(torch.cat([image, graph, action], dim=1)))
        return self.dropout(x).flatten(1)
