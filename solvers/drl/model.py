"""The paper's encoder-decoder policy (an attention model in the style of Kool et al.).

Encoder: node features (x, y, is_rnp) projected to ``embed_dim`` (128) dimensions, then
``n_layers`` (3) blocks of multi-head self-attention (``n_heads`` = 8) and a feed-forward
layer, each with a residual connection and layer normalisation.

Decoder, one step per action: the context is the current node's embedding, the mean of
all node embeddings and the normalised energy left; it queries the nodes through a
multi-head glimpse, whose output scores every node with single-head attention logits,
clipped to ``[-clip, clip]`` by ``clip * tanh`` (clip = 10). Masked actions get ``-inf``.
Besides one logit per node (an RNP: land there; an AOI: fly to it) there is one per RNP for
flying over it without landing, scored against its own projection of the RNP's embedding.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields
from functools import lru_cache

import torch
from torch import nn


@dataclass(frozen=True)
class ModelConfig:
    """The policy's sizes (saved with every checkpoint)."""

    embed_dim: int = 128
    n_layers: int = 3
    n_heads: int = 8
    ff_dim: int = 512
    clip: float = 10.0
    n_features: int = 3
    #: Also give the decoder the embedding of the sortie's start RNP, where the UGV is (not in
    #: the paper; off by default). Its projection starts at zero, so that a policy trained
    #: without it can be fine-tuned with it from the same behaviour.
    start_context: bool = False

    def to_dict(self) -> dict:
        return asdict(self)


class EncoderLayer(nn.Module):
    """Self-attention and feed-forward, each followed by a residual sum and layer normalisation."""

    def __init__(self, config: ModelConfig):
        super().__init__()
        self.attention = nn.MultiheadAttention(config.embed_dim, config.n_heads, batch_first=True)
        self.norm_attention = nn.LayerNorm(config.embed_dim)
        self.feed_forward = nn.Sequential(
            nn.Linear(config.embed_dim, config.ff_dim), nn.ReLU(), nn.Linear(config.ff_dim, config.embed_dim)
        )
        self.norm_feed_forward = nn.LayerNorm(config.embed_dim)

    def forward(self, h: torch.Tensor) -> torch.Tensor:
        return self.norm_feed_forward((h := self.norm_attention(h + self._attend(h))) + self.feed_forward(h))

    def _attend(self, h: torch.Tensor) -> torch.Tensor:
        """Self-attention with the weights of ``self.attention``, written as plain matrix products.

        The same function as ``nn.MultiheadAttention``, but its backward pass on CPU is faster
        than the fused kernel's for sequences this short (in float32 1.5 times, under bfloat16
        autocast ten times).
        """
        a = self.attention
        b, m, d = h.shape
        heads = a.num_heads
        qkv = nn.functional.linear(h, a.in_proj_weight, a.in_proj_bias).view(b, m, 3, heads, d // heads)
        q, k, v = qkv.permute(2, 0, 3, 1, 4)  # each [B, heads, M, d / heads]
        weights = (q @ k.transpose(-1, -2) / math.sqrt(d // heads)).softmax(dim=-1)
        return a.out_proj((weights @ v).transpose(1, 2).reshape(b, m, d))


@dataclass
class Encoded:
    """What the decoder reuses at every step: the encoder's output, projected once.

    Attributes
    ----------
    node_query
        ``[B, M, d]`` the current node's share of the decoder's query (its embedding times the
        context projection's node columns).
    graph_query
        ``[B, d]`` the mean embedding's share of the query.
    glimpse_key, glimpse_value
        ``[B, heads, M, d / heads]``.
    logit_key
        ``[B, M + R, d]`` (the last R score flying over an RNP instead of landing there).
    start_query
        ``[B, M, d]`` the sortie start's share of the query (``config.start_context`` only).
    """

    node_query: torch.Tensor
    graph_query: torch.Tensor
    glimpse_key: torch.Tensor
    glimpse_value: torch.Tensor
    logit_key: torch.Tensor
    start_query: torch.Tensor | None = None

    def repeat(self, times: int) -> Encoded:
        """Each instance's encoding repeated ``times`` times in a row (for many rollouts per instance).

        The encoding of one instance is expanded without copying: the decoder's products then
        read one instance's keys for every row, from cache.
        """
        if self.graph_query.shape[0] == 1:
            return Encoded(*(None if t is None else t.expand(times, *t.shape[1:]) for t in astuple_shallow(self)))
        return Encoded(*(None if t is None else t.repeat_interleave(times, dim=0) for t in astuple_shallow(self)))


def astuple_shallow(encoded: Encoded) -> tuple:
    """The fields of ``encoded`` in order, not copied (``dataclasses.astuple`` would deep-copy tensors)."""
    return tuple(getattr(encoded, f.name) for f in fields(encoded))


class AttentionModel(nn.Module):
    """The policy: :meth:`encode` once per instance, then :meth:`log_probs` once per step."""

    def __init__(self, config: ModelConfig | None = None):
        super().__init__()
        self.config = config = config or ModelConfig()
        if config.embed_dim % config.n_heads:
            raise ValueError(f"embed_dim {config.embed_dim} is not a multiple of n_heads {config.n_heads}")
        d = config.embed_dim
        self.embed = nn.Linear(config.n_features, d)
        self.layers = nn.ModuleList(EncoderLayer(config) for _ in range(config.n_layers))
        self.project_nodes = nn.Linear(d, 3 * d, bias=False)
        self.project_context = nn.Linear(2 * d + 1, d, bias=False)
        self.project_glimpse = nn.Linear(d, d, bias=False)
        self.project_fly_over = nn.Linear(d, d, bias=False)
        if config.start_context:
            self.project_start = nn.Linear(d, d, bias=False)
            nn.init.zeros_(self.project_start.weight)
        self.compiled = False
        self.bfloat16 = False

    def accelerate(self, *, compile: bool = False, bfloat16: bool = False) -> AttentionModel:
        """Choose how the policy runs (not what it computes, up to rounding); returns self.

        Parameters
        ----------
        compile
            Run the decoder's step compiled by ``torch.compile``. It pays in long runs
            (training): the first calls of each batch shape and grad mode compile (tens of
            seconds on a small CPU).
        bfloat16
            Run the encoder's matrix products in bfloat16 (``torch.autocast``): several times
            faster on CPUs with bfloat16 matrix units (AMX); the decoder stays float32.
        """
        self.compiled, self.bfloat16 = compile, bfloat16
        return self

    def encode(self, features: torch.Tensor, n_rnp: int) -> Encoded:
        """Embed the nodes ``[B, M, n_features]``, of which the first ``n_rnp`` are RNPs."""
        with torch.autocast(features.device.type, dtype=torch.bfloat16, enabled=self.bfloat16):
            return self._encode(features, n_rnp)

    def _encode(self, features: torch.Tensor, n_rnp: int) -> Encoded:
        h = self.embed(features)
        for layer in self.layers:
            h = layer(h)
        d = self.config.embed_dim
        key, value, logit_key = self.project_nodes(h).chunk(3, dim=-1)
        logit_key = torch.cat([logit_key, self.project_fly_over(h[:, :n_rnp])], dim=1)
        # The context projection is linear in [current node, mean, energy]: project the first two once.
        w = self.project_context.weight
        start = self.project_start(h) if self.config.start_context else None
        encoded = Encoded(h @ w[:, :d].T, h.mean(dim=1) @ w[:, d : 2 * d].T, self._heads(key), self._heads(value),
                          logit_key, start)
        return Encoded(*(None if t is None else t.float().contiguous() for t in astuple_shallow(encoded)))

    def _heads(self, x: torch.Tensor) -> torch.Tensor:
        b, m, d = x.shape
        return x.reshape(b, m, self.config.n_heads, d // self.config.n_heads).transpose(1, 2)

    def log_probs(self, encoded: Encoded, current: torch.Tensor, energy_left: torch.Tensor,
                  mask: torch.Tensor, start: torch.Tensor | None = None) -> torch.Tensor:
        """``[B, M + R]`` log-probabilities of the next action (``-inf`` where ``mask`` is False).

        Rows whose mask is all False get a uniform distribution (their action is ignored).
        ``start`` (the sortie's start RNP) is read only with ``config.start_context``.
        """
        d = self.config.embed_dim
        energy_weight = self.project_context.weight[:, 2 * d]
        start_query = encoded.start_query if self.config.start_context else None
        step = _compiled_step() if self.compiled else _step
        return step(encoded.node_query, encoded.graph_query, encoded.glimpse_key, encoded.glimpse_value,
                    encoded.logit_key, start_query, current, start, energy_left, energy_weight,
                    self.project_glimpse.weight, mask, self.config.clip)


def _step(node_query, graph_query, glimpse_key, glimpse_value, logit_key, start_query, current, start, energy_left,
          energy_weight, glimpse_weight, mask, clip: float) -> torch.Tensor:
    """One decoder step: the ``[B, M + R]`` masked log-probabilities (a pure function of tensors, to compile)."""
    rows = torch.arange(current.shape[0], device=current.device)
    query = node_query[rows, current] + graph_query + energy_left.unsqueeze(1) * energy_weight
    if start_query is not None:
        query = query + start_query[rows, start]
    heads, m, dk = glimpse_key.shape[1:]
    d = heads * dk
    q = query.view(-1, heads, 1, dk)  # against keys [B, h, M, d / h]
    dead = ~mask.any(dim=1, keepdim=True)
    mask = mask | dead
    n_rnp = mask.shape[1] - m
    # The glimpse looks at the nodes some allowed action goes to.
    seen = torch.cat([mask[:, :n_rnp] | mask[:, m:], mask[:, n_rnp:m]], dim=1)
    if glimpse_key.stride(0) == 0:
        # Every row reads one instance's keys (many rollouts of one instance, expanded without
        # copying): matrix products with that instance's keys, no [B, h, M, d / h] temporaries.
        compat = torch.einsum("bhd,hmd->bhm", q.squeeze(2), glimpse_key[0]) / math.sqrt(dk)
        attention = compat.masked_fill(~seen.unsqueeze(1), float("-inf")).softmax(dim=-1)
        glimpse = torch.einsum("bhm,hmd->bhd", attention, glimpse_value[0]).reshape(-1, d) @ glimpse_weight.T
        logits = glimpse @ logit_key[0].T
    else:
        # Products with one query are broadcast sums: much faster than batched matrix products here.
        compat = (q * glimpse_key).sum(-1) / math.sqrt(dk)  # [B, h, M]
        attention = compat.masked_fill(~seen.unsqueeze(1), float("-inf")).softmax(dim=-1)
        glimpse = (attention.unsqueeze(-1) * glimpse_value).sum(2).reshape(-1, d) @ glimpse_weight.T
        logits = (logit_key * glimpse.unsqueeze(1)).sum(-1)
    logits = clip * torch.tanh(logits / math.sqrt(d))
    return logits.masked_fill(~mask, float("-inf")).log_softmax(dim=-1)


@lru_cache(maxsize=1)
def _compiled_step():
    return torch.compile(_step, dynamic=False)
