"""ACRG: the Agent-Centric Relation Graph visual representation (Hu et al., TCSVT 2023, section III-B).

One step, for a batch of ``B`` states (N = 100 DETR rows as graph nodes):

1. node inputs from the DETR rows: ``X_h = [h1, h2, c, s]`` for the Object Horizontal Relationship
   Graph (OHRG) and ``X_d = [v1, v2, d, s, c]`` for the Agent-Target Distance Relationship Graph
   (ATDRG), where only the target's node carries its depth ``d`` (:func:`node_inputs`);
2. ``Z_h = ReLU(A_h . X_h . W_h)`` and ``Z_d = ReLU(A_d . X_d . W_d)``, each [N, N] (Eqs. 1-2,
   :class:`RelationGraph`);
3. ``Z_t = ReLU(FC([Z_h, Z_d]))`` (Eq. 3) and ``F = Z_t . f`` with the detection features ``f``
   [N, 256] (Eq. 4), then the release's node projection (:class:`AgentCentricRelationGraph`);
4. a transformer with ``F`` as keys and values and the position-encoded global feature ``G_p``
   [49, 256] as queries (8 heads, 1 layer; :mod:`agents.methods.attention`);
5. its 49 x 256 output -> Linear(256,128)+ReLU -> Linear(128,64)+ReLU, plus the previous action
   embedded as a 50th 64-d token -> 3200 to the shared policy (SPEC 4).

The ablations of the paper's Tables III-V are constructor options, named in :data:`VARIANTS` and
built by :func:`build_acrg`. ``docs/methods/acrg.md`` ties each detail to the paper.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import torch
from torch import nn
from torch.nn.functional import one_hot, relu

from agents.methods.attention import MultiHeadAttention, SiameseAttention, Transformer, sine_position_embedding
from agents.methods.base import ActionTokenVisual, NavigationModel, Observations
from agents.methods.complexity import component_parameters as _component_parameters
from agents.methods.detections import drop_below as _drop_below
from agents.methods.detections import top_per_label as _top_per_label
from agents.methods.policy import N_ACTIONS, weights_init
from agents.perception.detect import (
    BOX_FRAME,
    DETR_BOX,
    DETR_FEATURE,
    DETR_LABEL,
    DETR_PAD_ROW,
    DETR_SCORE,
    MAX_DETR_ROWS,
    N_CATEGORIES,
)

NODE_INPUTS: Mapping[str, str] = {
    "h1": "left box edge x1 / 300",
    "h2": "right box edge x2 / 300",
    "v1": "top box edge y1 / 300",
    "v2": "bottom box edge y2 / 300",
    "c": "detection confidence",
    "s": "semantic label / 22 (1/22..1; 0 for a null node)",
    "i": "target indicator: 1 where the label is the target's",
    "d": "mean depth in the box, metres: the target's node only (all nodes with depth_all_nodes)",
    "th1": "h1 on the target's node only (the release's horizontal-graph input)",
    "th2": "h2 on the target's node only",
    "tv1": "v1 on the target's node only",
    "tv2": "v2 on the target's node only",
}
"""Per-node scalars a graph may read (:func:`node_inputs`); null nodes (label 23) are all zero."""

OHRG_INPUTS = ("h1", "h2", "c", "s")  # X_h, section III-B: horizontal coordinates, confidence, label
ATDRG_INPUTS = ("v1", "v2", "d", "s", "c")  # X_d: vertical coordinates, depth, label, confidence
ACRG_GRAPHS: Mapping[str, tuple[str, ...]] = {"ohrg": OHRG_INPUTS, "atdrg": ATDRG_INPUTS}
ATTENTIONS = ("transformer", "siamese", "mha", "none")
PREDICTED_DEPTH, TRUE_DEPTH = 0, 1  # columns of ``detr_depth``


# --- graph inputs ----------------------------------------------------------------------------------


def node_inputs(detr: torch.Tensor, target: torch.Tensor, detr_depth: torch.Tensor, *,
                depth_all_nodes: bool = False, ground_truth_depth: bool = False) -> dict[str, torch.Tensor]:
    """The per-node scalars of :data:`NODE_INPUTS` from one batch of DETR rows.

    The target's node is its most confident detection (rows with the target's label: ``target + 1``);
    none when the target is not detected, and then no node has a depth (paper: "only the target node
    has a real estimated depth value d, and the depth values of other nodes are set to 0").

    Args:
        detr: [B, N, 264] DETR rows (label 23 = no object).
        target: long [B], index 0..21 into the target categories.
        detr_depth: [B, N, 2] mean SARPN-predicted and ground-truth depth per row.
        depth_all_nodes: every real node gets its depth (Table III "Multi-depth ACRG").
        ground_truth_depth: read the ground-truth column instead of SARPN's.

    Returns:
        name -> [B, N] float tensor, for every name of :data:`NODE_INPUTS`.
    """
    label = detr[..., DETR_LABEL].round().long()
    real = ((label >= 1) & (label <= N_CATEGORIES)).float()
    box = detr[..., DETR_BOX] / BOX_FRAME * real[..., None]
    conf = detr[..., DETR_SCORE] * real
    is_target = (label == target.long()[:, None] + 1) & (real > 0)
    # argmax returns the first maximum, so ties go to the earlier (better-ranked) row
    best = conf.masked_fill(~is_target, -1.0).argmax(1)
    target_node = one_hot(best, detr.shape[1]).float() * is_target.any(1, keepdim=True).float()
    depth = detr_depth[..., TRUE_DEPTH if ground_truth_depth else PREDICTED_DEPTH]
    h1, v1, h2, v2 = box.unbind(-1)
    return {
        "h1": h1, "h2": h2, "v1": v1, "v2": v2, "c": conf,
        "s": label.float() / N_CATEGORIES * real,
        "i": is_target.float(),
        "d": depth * (real if depth_all_nodes else target_node),
        "th1": h1 * target_node, "th2": h2 * target_node, "tv1": v1 * target_node, "tv2": v2 * target_node,
    }


def graph_input(nodes: Mapping[str, torch.Tensor], names: Sequence[str]) -> torch.Tensor:
    """A graph's node input ``X`` [B, N, C] from :func:`node_inputs`, columns in the order of ``names``."""
    return torch.stack([nodes[n] for n in names], dim=-1)


NODE_ORDERS = ("store", "label")
"""How the 100 node slots are ordered: ``store``, as the store writes them (by confidence, then visible pixels:
the oracle's confidences are all 1), or ``label``, by category label (stable within a label, padding last)."""


def by_label(detr: torch.Tensor, detr_depth: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """The rows sorted by label, ascending and stable (the store's order within a label; padding, 23, last)."""
    order = torch.argsort(detr[..., DETR_LABEL].round(), dim=1, stable=True)
    return (detr.gather(1, order[..., None].expand_as(detr)),
            detr_depth.gather(1, order[..., None].expand_as(detr_depth)))


def top_per_label(detr: torch.Tensor, detr_depth: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """The released agents' preprocessing (:func:`agents.methods.detections.top_per_label`), store padding.

    The paper does not mention it, so ACRG uses it only in its ``release`` variant.

    Args:
        detr: [B, N, 264] DETR rows.
        detr_depth: [B, N, 2] their depths.

    Returns:
        ``(detr, detr_depth)`` of the same shapes; the rest padded as the store pads (label 23, zeros).
    """
    return _top_per_label(detr, detr_depth, pad_row=torch.tensor(DETR_PAD_ROW))


def drop_below(detr: torch.Tensor, detr_depth: torch.Tensor, min_score: float
               ) -> tuple[torch.Tensor, torch.Tensor]:
    """:func:`agents.methods.detections.drop_below` on the DETR rows and their depths (padded with zeros)."""
    return _drop_below(detr, detr_depth, min_score=min_score)


def unit_confidence(detr: torch.Tensor) -> torch.Tensor:
    """Every row that is not padding scored 1, as the oracle scores its rows: the learned detector's boxes and
    features without its confidences, so that a run with and without it measures what ACRG's ``c`` carries."""
    padding = detr[..., DETR_LABEL] == DETR_PAD_ROW[DETR_LABEL]
    return torch.cat([detr[..., :DETR_SCORE], torch.where(padding, detr[..., DETR_SCORE], 1.0)[..., None],
                      detr[..., DETR_SCORE + 1:]], dim=-1)


# --- graphs ----------------------------------------------------------------------------------------


class RelationGraph(nn.Module):
    """One graph convolution over the N nodes: ``Z = ReLU(A . X . W)`` (Eqs. 1-2).

    ``W`` [C, N] embeds each node; ``A`` [N, N] mixes the nodes. The paper learns ``A`` as "an
    N x N fully connected layer"; its complexity table (148,630 graph parameters) counts four such
    layers per graph with ReLUs between them, as the author's release has them
    (``graph_relation_*_group``), so ``adjacency_layers`` is 4 by default; 1 is Eq. (1) to the letter.

    Args:
        in_features: ``C``, the node input width (4 for X_h, 5 for X_d).
        nodes: ``N`` (100).
        adjacency_layers: fully connected N x N layers that make up ``A``.
    """

    def __init__(self, in_features: int, nodes: int = MAX_DETR_ROWS, adjacency_layers: int = 4):
        super().__init__()
        if adjacency_layers < 1:
            raise ValueError(f"adjacency_layers={adjacency_layers}; a relation graph needs at least one")
        self.W = nn.Linear(in_features, nodes)
        layers: list[nn.Module] = []
        for _ in range(adjacency_layers):
            layers += [nn.Linear(nodes, nodes), nn.ReLU()]
        self.A = nn.Sequential(*layers)
        # the release puts a ReLU after every layer, W included; with one layer, Eq. (1) has none there
        self.relu_after_w = adjacency_layers > 1

    def forward(self, X: torch.Tensor) -> torch.Tensor:
        """Node inputs ``X`` [B, N, C] -> relation representation ``Z`` [B, N (nodes), N (embedding)]."""
        XW = self.W(X)
        if self.relu_after_w:
            XW = relu(XW)
        return self.A(XW.transpose(1, 2)).transpose(1, 2)  # A acts on the node axis


COORDINATES = ("h1", "v1", "h2", "v2")  # the release projection's order


def named_coordinates(graphs: Mapping[str, Sequence[str]], vector_inputs: Sequence[str] = ()) -> tuple[str, ...]:
    """The box coordinates (of ``h1 v1 h2 v2``, in that order) that some graph or vector input reads."""
    named = {c for cols in graphs.values() for c in cols} | set(vector_inputs)
    return tuple(c for c in COORDINATES if c in named)


class AgentCentricRelationGraph(nn.Module):
    """OHRG and ATDRG, their fusion ``Z_t`` (Eq. 3) and the ACRG representation ``F = Z_t . f`` (Eq. 4).

    The release (not the paper's text) then concatenates each node's box, label and indicator to
    ``F`` and projects back to 256 with a ReLU (``graph_detection``, Linear(262, 256)); the paper's
    graph parameter count includes that layer, and it gives the transformer where each node is and
    which is the target. ``node_projection=False`` feeds ``F`` straight to the transformer. Only the
    box coordinates a graph (or a vector input) names enter the projection (:func:`named_coordinates`),
    so that ``ohrg-only`` sees no vertical coordinate and ``atdrg-only`` no horizontal one; ACRG's two
    graphs name all four, as the release's projection has them.

    Args:
        graphs: graph name -> its node inputs (names of :data:`NODE_INPUTS`), e.g. :data:`ACRG_GRAPHS`.
        vector_inputs: node inputs appended to ``F`` before the projection without a graph (Table III
            "Simple-depth ACRG": the depth vector ``d_hat = [d, v1, v2, c, s]``).
        nodes: ``N``.
        feature_dim: width of ``f`` (256).
        adjacency_layers: see :class:`RelationGraph`.
        node_projection: the release's Linear(256 + coordinates + 2 + len(vector_inputs), 256) + ReLU after
            Eq. (4).
        projection_coordinates: the box coordinates the projection reads (None: those the graphs and vector
            inputs name, :func:`named_coordinates`).
    """

    def __init__(self, graphs: Mapping[str, Sequence[str]] = ACRG_GRAPHS, vector_inputs: Sequence[str] = (),
                 nodes: int = MAX_DETR_ROWS, feature_dim: int = 256, adjacency_layers: int = 4,
                 node_projection: bool = True, projection_coordinates: Sequence[str] | None = None):
        super().__init__()
        unknown = sorted(({n for cols in graphs.values() for n in cols} | set(vector_inputs)) - set(NODE_INPUTS))
        if not graphs or unknown:
            raise ValueError(f"graphs {dict(graphs)} / vector_inputs {tuple(vector_inputs)}: need at least one "
                             f"graph and node inputs among {', '.join(NODE_INPUTS)} (unknown: {unknown})")
        if vector_inputs and not node_projection:
            raise ValueError("vector_inputs enter through the node projection; set node_projection=True")
        self.inputs = {name: tuple(cols) for name, cols in graphs.items()}
        self.vector_inputs = tuple(vector_inputs)
        self.graphs = nn.ModuleDict({name: RelationGraph(len(cols), nodes, adjacency_layers)
                                     for name, cols in self.inputs.items()})
        # Eq. (3): an FC that compresses the stacked graphs, per (node, embedding) entry, as the
        # release does (Linear(2, 1) over [Z_h, Z_d]); one graph needs no fusion (paper: F = Z_h . f)
        self.fusion = nn.Linear(len(graphs), 1) if len(graphs) > 1 else None
        if projection_coordinates is None:
            projection_coordinates = named_coordinates(self.inputs, self.vector_inputs)
        self.coordinates = tuple(projection_coordinates)
        extra = len(self.coordinates) + 2 + len(self.vector_inputs)  # coordinates, label, indicator, vector inputs
        self.projection = nn.Linear(feature_dim + extra, feature_dim) if node_projection else None

    def relations(self, nodes: Mapping[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        """Each graph's ``Z`` [B, N, N] (``Z_h``, ``Z_d``, ...) from :func:`node_inputs`."""
        return {name: graph(graph_input(nodes, self.inputs[name])) for name, graph in self.graphs.items()}

    def forward(self, nodes: Mapping[str, torch.Tensor], f: torch.Tensor, *, skip_relations: bool = False
                ) -> torch.Tensor:
        """:func:`node_inputs` and detection features ``f`` [B, N, 256] -> ACRG representation ``F`` [B, N, 256].

        ``skip_relations`` leaves Eqs. (1)-(4) out (``F = f``) and keeps the node projection: the
        transformer pretraining's input (see :meth:`ACRGVisual.forward`).
        """
        if skip_relations:
            F = f
        else:
            Z = list(self.relations(nodes).values())
            if self.fusion is None:
                Z_t = Z[0]
            else:
                Z_t = relu(self.fusion(torch.stack(Z, dim=-1)).squeeze(-1))
            F = Z_t @ f  # Eq. 4: Z_t [N, N] as an attention map over the nodes' features
        if self.projection is None:
            return F
        extra = graph_input(nodes, self.coordinates + ("s", "i") + self.vector_inputs)
        return relu(self.projection(torch.cat([F, extra], dim=-1)))


class ConcatAssociation(nn.Module):
    """Table IV "w/o transformer": change the dimensions of ``F`` and ``G_p``, concatenate, no attention.

    ``F``'s node axis is mapped to the ``hw`` image positions by a linear layer, each position's
    graph token is concatenated to its ``G_p`` token and projected back to ``d`` (our reading of
    the paper's one sentence).

    Args:
        nodes: ``N``.
        queries: ``hw`` (49).
        d_model: token width (256).
    """

    def __init__(self, nodes: int = MAX_DETR_ROWS, queries: int = 49, d_model: int = 256):
        super().__init__()
        self.node_map = nn.Linear(nodes, queries)
        self.fuse = nn.Linear(2 * d_model, d_model)

    def forward(self, F: torch.Tensor, G_p: torch.Tensor) -> torch.Tensor:
        """``F`` [B, N, d], ``G_p`` [B, hw, d] -> [B, hw, d]."""
        F_hw = self.node_map(F.transpose(1, 2)).transpose(1, 2)
        return relu(self.fuse(torch.cat([G_p, F_hw], dim=-1)))


# --- the visual representation ---------------------------------------------------------------------


class ACRGVisual(ActionTokenVisual):
    """ACRG's visual representation: graphs, transformer, 49 visual tokens and an action token -> [N, 3200].

    Args:
        graphs: graph name -> node inputs (default OHRG ``X_h`` and ATDRG ``X_d``).
        vector_inputs: node inputs appended without a graph (simple-depth).
        adjacency_layers: N x N layers per graph's ``A`` (4, the complexity table's; 1 = Eq. 1 literally).
        node_projection: the release's projection of [F, box, label, indicator] after Eq. (4).
        depth_all_nodes: every node carries its depth, not only the target's (multi-depth).
        ground_truth_depth: ground-truth depth instead of SARPN's prediction.
        top_per_label: keep the most confident row per label first, as the released agents do.
        attention: how ``F`` meets ``G_p``: ``transformer``, ``siamese``, ``mha`` or ``none``.
        heads: attention heads (transformer, mha).
        layers: encoder and decoder layers each (transformer).
        feedforward: the transformer's feed-forward width.
        dropout: the attention blocks' dropout.
        d_model: width of ``f``, ``G_p`` and ``F`` (256).
        nodes: ``N``, DETR rows per state (100).
        resnet_channels: channels of the ResNet map (512).
        grid: the ResNet map's height and width (7).
        projection_coordinates: see :class:`AgentCentricRelationGraph`.
        node_order: see :data:`NODE_ORDERS`.
        min_score: rows scoring under it read as padding (:func:`drop_below`; 0: every stored row).
        unit_confidence: the rows kept score 1 (:func:`unit_confidence`), as the oracle's do.
    """

    observations = ("resnet", "detr", "detr_depth")
    output_dim = 3200
    encoding_dim = 3136

    def __init__(self, graphs: Mapping[str, Sequence[str]] = ACRG_GRAPHS, vector_inputs: Sequence[str] = (),
                 adjacency_layers: int = 4, node_projection: bool = True, depth_all_nodes: bool = False,
                 ground_truth_depth: bool = False, top_per_label: bool = False, attention: str = "transformer",
                 heads: int = 8, layers: int = 1, feedforward: int = 512, dropout: float = 0.1,
                 d_model: int = 256, nodes: int = MAX_DETR_ROWS, resnet_channels: int = 512, grid: int = 7,
                 projection_coordinates: Sequence[str] | None = None, node_order: str = "store",
                 min_score: float = 0.0, unit_confidence: bool = False):
        super().__init__()
        self.min_score = float(min_score)
        self.unit_confidence = unit_confidence
        if node_order not in NODE_ORDERS:
            raise ValueError(f"node_order={node_order!r}; expected one of {', '.join(NODE_ORDERS)}")
        self.node_order = node_order
        if attention not in ATTENTIONS:
            raise ValueError(f"attention={attention!r}; expected one of {', '.join(ATTENTIONS)}")
        if (grid * grid + 1) * 64 != self.output_dim:
            raise ValueError(f"grid={grid} gives {(grid * grid + 1) * 64} outputs; the policy expects "
                             f"{self.output_dim} (7 x 7 + 1 tokens of 64)")
        self.depth_all_nodes = depth_all_nodes
        self.ground_truth_depth = ground_truth_depth
        self.top_per_label = top_per_label
        self.graph = AgentCentricRelationGraph(graphs, vector_inputs, nodes, d_model, adjacency_layers,
                                               node_projection, projection_coordinates)
        self.global_conv = nn.Conv2d(resnet_channels, d_model, 1)
        self.register_buffer("position", sine_position_embedding(grid, d_model), persistent=False)
        if attention == "transformer":
            self.transformer: nn.Module = Transformer(d_model, heads, layers, feedforward, dropout)
        elif attention == "mha":
            self.transformer = MultiHeadAttention(d_model, heads, dropout)
        elif attention == "siamese":
            self.transformer = SiameseAttention(d_model)
        else:
            self.transformer = ConcatAssociation(nodes, grid * grid, d_model)
        self.visual_rep_embedding = nn.Sequential(nn.Linear(d_model, 128), nn.ReLU(), nn.Linear(128, 64), nn.ReLU())
        self.embed_action = nn.Linear(N_ACTIONS, 64)
        # the paper's complexity-table columns (agents.methods.complexity); "none" has no attention
        self.components = {"transformer": ("transformer",) if attention != "none" else (), "graph": ("graph",)}
        self.apply(weights_init)  # the public code's init; MultiheadAttention's in_proj stays Xavier
        with torch.no_grad():
            self.global_conv.weight.mul_(nn.init.calculate_gain("relu"))  # as VTNet's and ACRG's code

    def global_feature(self, resnet: torch.Tensor) -> torch.Tensor:
        """ResNet map [B, 512, 7, 7] -> position-encoded global feature ``G_p`` [B, 49, 256]."""
        G = relu(self.global_conv(resnet)) + self.position
        return G.flatten(2).transpose(1, 2)

    def forward(self, obs: Observations, prev_action: torch.Tensor, *, skip_graph: bool = False) -> torch.Tensor:
        """One step: :meth:`encode` then the action token (``prev_action`` one-hot [B, 6], zeros at an episode's
        first step) -> [B, 3200]: 49 visual tokens and the action token, 64 each."""
        return self.with_action(self.encode(obs, skip_graph=skip_graph), prev_action)

    def encode(self, obs: Observations, *, skip_graph: bool = False) -> torch.Tensor:
        """The visual tokens of one step.

        Args:
            obs: ``detr`` [B, 100, 264], ``target`` long [B], ``resnet`` [B, 512, 7, 7], ``detr_depth`` [B, 100, 2].
            skip_graph: the paper's transformer pretraining, which "skips the graph module": Eqs. (1)-(4)
                are left out (``F = f``), but the release's node projection still adds each node's box,
                label and target indicator. Without it the transformer would not know the target, and
                its pretraining labels (the expert's first action towards the target) could not be
                learned much beyond the action prior (measured on mini: val accuracy 0.43; the most frequent
                action alone scores 0.40).
                ``node_projection=False`` (Eqs. 1-4 literally) has no projection, so there ``F = f``.

        Returns:
            ``Z`` [B, 3136]: the 49 visual tokens of 64, flattened.
        """
        detr, depth = obs["detr"].float(), obs["detr_depth"].float()
        if self.min_score > 0:
            detr, depth = drop_below(detr, depth, self.min_score)
        if self.unit_confidence:
            detr = unit_confidence(detr)
        if self.top_per_label:
            detr, depth = top_per_label(detr, depth)
        if self.node_order == "label":
            detr, depth = by_label(detr, depth)
        f = detr[..., DETR_FEATURE]
        nodes = node_inputs(detr, obs["target"], depth, depth_all_nodes=self.depth_all_nodes,
                            ground_truth_depth=self.ground_truth_depth)
        F = self.graph(nodes, f, skip_relations=skip_graph)
        G_p = self.global_feature(obs["resnet"].float())
        return self.visual_rep_embedding(self.transformer(F, G_p)).flatten(1)  # [B, 49 x 64]


# --- variants --------------------------------------------------------------------------------------

VARIANTS: dict[str, dict] = {
    "acrg": {},
    # Table III, graphs and their inputs ("/" = one graph, "+" = separate graphs)
    "ohrg-only": {"graphs": {"ohrg": OHRG_INPUTS}},
    "atdrg-only": {"graphs": {"atdrg": ATDRG_INPUTS}},
    "graphs-h-d-v": {"graphs": {"h": ("h1", "h2", "c", "s"), "d": ("d", "s", "c"), "v": ("v1", "v2", "s", "c")}},
    "graphs-hv-d": {"graphs": {"hv": ("h1", "h2", "v1", "v2", "c", "s"), "d": ("d", "s", "c")}},
    "graphs-hdv": {"graphs": {"hdv": ("h1", "h2", "v1", "v2", "d", "s", "c")}},
    # Table III, depth
    "multi-depth": {"depth_all_nodes": True},
    "simple-depth": {"graphs": {"ohrg": OHRG_INPUTS}, "vector_inputs": ("d", "v1", "v2", "c", "s")},
    "gt-depth": {"ground_truth_depth": True},
    # Table IV (pretraining is the trainer's: see pretrains_attention)
    "siamese": {"attention": "siamese"},
    "mha": {"attention": "mha"},
    "mha-no-pretrain": {"attention": "mha"},
    "no-pretrain": {},
    "no-transformer": {"attention": "none"},
    # Table V (8 heads, 1 layer is "acrg")
    "heads4-layers1": {"heads": 4, "layers": 1},
    "heads4-layers2": {"heads": 4, "layers": 2},
    "heads4-layers4": {"heads": 4, "layers": 4},
    "heads8-layers2": {"heads": 8, "layers": 2},
    "heads8-layers4": {"heads": 8, "layers": 4},
    "heads8-layers6": {"heads": 8, "layers": 6},
    # beyond the tables: the author's release, and Eqs. (1)-(4) read literally
    "release": {"graphs": {"ohrg": ("s", "tv1", "tv2", "th1", "th2", "i"), "atdrg": ("s", "d", "i")},
                "top_per_label": True, "projection_coordinates": COORDINATES},  # the release's projection
    "eq-literal": {"adjacency_layers": 1, "node_projection": False},
    "label-order": {"node_order": "label"},
    "score-0.3": {"min_score": 0.3},
    "score-0.3-c1": {"min_score": 0.3, "unit_confidence": True},
}
"""Variant name -> :class:`ACRGVisual` keyword overrides; the first is the default."""

VARIANT_ROWS: dict[str, str] = {
    "acrg": "Tables III-V: ACRG (h.+d./v.), 8 heads, 1 layer, pretrained transformer",
    "ohrg-only": "Table III: OHRG (h.)",
    "atdrg-only": "Table III: ATDRG (d./v.)",
    "graphs-h-d-v": "Table III: h.+d.+v. (three graphs)",
    "graphs-hv-d": "Table III: h./v.+d. (horizontal and vertical in one graph, depth in another)",
    "graphs-hdv": "Table III: h./d./v. (one graph)",
    "multi-depth": "Table III: Multi-depth ACRG (every node gets its depth)",
    "simple-depth": "Table III: Simple-depth ACRG (OHRG only, the depth vector appended; Fig. 8)",
    "gt-depth": "not in the tables: ground-truth depth instead of SARPN's",
    "siamese": "Table IV: siamese attention",
    "mha": "Table IV: MHA (w. pre-train)",
    "mha-no-pretrain": "Table IV: MHA (w/o pre-train)",
    "no-pretrain": "Table IV: transformer (w/o pre-train)",
    "no-transformer": "Table IV: w/o transformer",
    "heads4-layers1": "Table V: 4 heads, 1 layer",
    "heads4-layers2": "Table V: 4 heads, 2 layers",
    "heads4-layers4": "Table V: 4 heads, 4 layers",
    "heads8-layers2": "Table V: 8 heads, 2 layers",
    "heads8-layers4": "Table V: 8 heads, 4 layers",
    "heads8-layers6": "Table V: 8 heads, 6 layers",
    "release": "not in the paper: the author's release (6-input horizontal, 3-input depth graph, one row per label)",
    "eq-literal": "not in the paper's tables: Eqs. (1)-(4) literally (one N x N layer per A, no node projection)",
    "label-order": "not in the paper: the node slots sorted by category label (the release's order) instead of "
                   "by confidence, then visible pixels",
    "score-0.3": "not in the paper: rows scoring under 0.3 read as padding (a learned detector's operating point, "
                 "chosen on val by presence F1; no change on the oracle's rows)",
    "score-0.3-c1": "not in the paper: score-0.3 with the kept rows scored 1, as the oracle's are (what the learned "
                    "confidences carry; no change on the oracle's rows)",
}
"""Variant name -> the paper row it reproduces (for ``--help`` and the docs)."""

NO_PRETRAIN = frozenset({"mha-no-pretrain", "no-pretrain", "no-transformer"})


def pretrains_attention(variant: str) -> bool:
    """Whether the trainer pretrains the variant's attention block by imitation first (section III-C)."""
    _check(variant)
    return variant not in NO_PRETRAIN


def _check(variant: str) -> None:
    if variant not in VARIANTS:
        raise ValueError(f"unknown ACRG variant {variant!r}; expected one of {', '.join(VARIANTS)}")


def build_acrg(variant: str = "acrg") -> NavigationModel:
    """The ACRG variant ``variant`` in front of the shared policy, freshly initialised.

    Raises:
        ValueError: an unknown variant (the message lists the valid names).
    """
    _check(variant)
    return NavigationModel(ACRGVisual(**VARIANTS[variant]))


def component_parameters(model: NavigationModel, *, attention: bool = True) -> dict[str, int]:
    """Parameters per component of the paper's complexity table: transformer, graph, policy, other (and all).

    Args:
        model: an ACRG :class:`~agents.methods.base.NavigationModel`.
        attention: count ``nn.MultiheadAttention``'s own weights (False: the paper's thop convention,
            which counts none of them; see :mod:`agents.methods.complexity`).

    Returns:
        ``transformer`` (the attention block), ``graph`` (OHRG, ATDRG, fusion and node projection),
        ``policy`` (``model.policy``), ``other`` (global conv, output MLP, action embedding) and ``all``.
    """
    return _component_parameters(model, attention=attention)
