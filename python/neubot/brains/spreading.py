"""Synaptic spreading (thesis ch. 10): coupling oscillators by projecting their internal connections.

Each internal connection source -> target of an oscillator is projected onto the corresponding neurons of
the oscillators up to `range` links away in the link graph: oscillator o's source neuron then also
drives the target neuron of every such oscillator o', with the same weight as inside o and no rescaling
(unlike Ijspeert's, the thesis's projections are symmetric in every direction and unscaled, 10.4.1).

The 8-neuron oscillator is left-right symmetric, so a connection is a mirrored pair of synapses (left and
right copies): the thesis counts 8 connections for the Table 9.3 network and gives each one range gene
per oscillator (ch. 10.3); both synapses of a pair spread over the same range.
"""

from __future__ import annotations

from collections import deque

import numpy as np

from neubot._types import is_int


def connection_classes(weights, mirror_half: int | None = None) -> list[list[tuple[int, int, float]]]:
    """The unit's internal connections, each a list of (source, target, weight) synapses.

    weights: n x n, w[target, source]. mirror_half: for a left-right symmetric unit whose neuron i mirrors
    neuron (i + mirror_half) mod n (4 for the 8-neuron oscillator), mirrored synapses form one connection;
    None: every synapse is a connection of its own. Order: by the left copy's (source, target).
    """
    w = np.asarray(weights, dtype=float)
    n = w.shape[0]
    if w.shape != (n, n):
        raise ValueError(f"weights must be square, got shape {w.shape}")
    synapses = [(s, t) for s in range(n) for t in range(n) if w[t, s] != 0.0]
    if mirror_half is None:
        return [[(s, t, float(w[t, s]))] for s, t in synapses]
    if not (is_int(mirror_half) and 0 < mirror_half < n):
        raise ValueError(f"mirror_half must be None or an integer in [1, {n - 1}], got {mirror_half!r}")
    classes, seen = [], set()
    for s, t in synapses:
        if (s, t) in seen:
            continue
        pair = {(s, t), ((s + mirror_half) % n, (t + mirror_half) % n)}
        seen |= pair
        classes.append([(a, b, float(w[b, a])) for a, b in sorted(pair) if w[b, a] != 0.0])
    return classes


def check_links(n_oscillators: int, links) -> None:
    """Raise ValueError for a link that does not join two different oscillators among n_oscillators."""
    for link in links:
        if len(link) != 2 or not all(is_int(x) for x in link):
            raise ValueError(f"link {tuple(link)!r} must be a pair of oscillator indices (integers)")
        a, b = link
        if not (0 <= a < n_oscillators and 0 <= b < n_oscillators) or a == b:
            raise ValueError(
                f"link ({a}, {b}) does not join two of the {n_oscillators} oscillators "
                "(one per actuated joint, in joint order)"
            )


def link_distances(n_oscillators: int, links) -> np.ndarray:
    """Hops between oscillators in the undirected link graph (a large number where unconnected)."""
    check_links(n_oscillators, links)
    adj: list[list[int]] = [[] for _ in range(n_oscillators)]
    for a, b in links:
        adj[a].append(b)
        adj[b].append(a)
    far = np.iinfo(np.int32).max
    dist = np.full((n_oscillators, n_oscillators), far, dtype=np.int64)
    for start in range(n_oscillators):
        dist[start, start] = 0
        todo = deque([start])
        while todo:
            u = todo.popleft()
            for v in adj[u]:
                if dist[start, v] == far:
                    dist[start, v] = dist[start, u] + 1
                    todo.append(v)
    return dist


def spread(classes, distances, ranges) -> list[tuple[int, int, int, int, float]]:
    """Couplings (from_osc, source, to_osc, target, weight) for ranges[o, c] = range of connection c of
    oscillator o (0: that connection stays inside its oscillator)."""
    ranges = np.asarray(ranges)
    n_osc = distances.shape[0]
    if ranges.shape != (n_osc, len(classes)):
        raise ValueError(f"need ranges of shape ({n_osc}, {len(classes)}), got {ranges.shape}")
    couplings: list[tuple[int, int, int, int, float]] = []  # (source osc, neuron, target osc, neuron, w)
    for o in range(n_osc):
        # the other oscillators in ascending order, with their distances (plain ints: this loop is a
        # sixth of a co-evolved robot's decode)
        others = [(int(v), int(distances[o, v])) for v in np.flatnonzero(distances[o] >= 1)]
        for c, synapses in enumerate(classes):
            r = int(ranges[o, c])
            for other, d in others:
                if d <= r:
                    couplings.extend([(o, s, other, t, w) for s, t, w in synapses])
    return couplings
