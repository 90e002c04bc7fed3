"""Next-collision times of the ring's N pairs in a tournament tree (a binary min-tree).

On a ring only the pairs next to a collision change their next collision time.
Leaf p of the tree holds pair p; every inner node holds the pair with the
earliest time among its two children, so the root is the next collision. A
collision of pair i changes the leaves i−1, i, i+1, which share all but their
lowest ancestors: :func:`tree_update_range` recomputes the few nodes above a
contiguous run of leaves level by level, O(log N) for the three together —
cheaper than three independent heap updates, and with no position bookkeeping.
"""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np

__all__ = ["EventQueue", "tree_arrays", "tree_build", "tree_top", "tree_update_range"]


class EventQueue(NamedTuple):
    """The tournament tree of :func:`tree_arrays`."""

    #: Leaves: the smallest power of two ≥ n.
    size: int
    #: ``tree[node]``: the pair with the earliest time below ``node``.
    tree: np.ndarray
    #: ``times[size + p]``: pair p's next collision time; ``times[node]``: the earliest below.
    times: np.ndarray


def tree_arrays(n) -> EventQueue:
    """The (empty) queue of n pairs: (size, tree, times).

    ``times[size + p]`` is pair p's next collision time (∞ for the padding
    leaves p ≥ n); an inner node holds the earliest time below it in
    ``times[node]`` and the pair that has it in ``tree[node]``. Keeping the
    times in the nodes makes each comparison read two adjacent entries instead
    of two indirect ones, which measured faster per collision than a tree of indices.
    """
    size = 1
    while size < n:
        size *= 2
    tree = np.empty(2 * size, dtype=np.int64)
    times = np.full(2 * size, np.inf)
    return EventQueue(size, tree, times)


@numba.njit(cache=True, nogil=True, inline="always")
def _pull(times, tree, node):
    left = 2 * node
    if times[left] <= times[left + 1]:
        times[node] = times[left]
        tree[node] = tree[left]
    else:
        times[node] = times[left + 1]
        tree[node] = tree[left + 1]


@numba.njit(cache=True, nogil=True)
def tree_build(times, tree, size, n):
    """Fill every node from the leaves (``times[size:size + n]`` already set)."""
    for p in range(size):
        tree[size + p] = p if p < n else n
    for node in range(size - 1, 0, -1):
        _pull(times, tree, node)


@numba.njit(cache=True, nogil=True)
def tree_update_range(times, tree, size, lo, hi):
    """Recompute the ancestors of leaves lo … hi (inclusive) after their times changed."""
    lo += size
    hi += size
    while lo > 1:
        lo >>= 1
        hi >>= 1
        for node in range(lo, hi + 1):
            _pull(times, tree, node)


@numba.njit(cache=True, nogil=True, inline="always")
def tree_top(tree):
    """The pair with the earliest collision (its time is ``times[1]``)."""
    return tree[1]
