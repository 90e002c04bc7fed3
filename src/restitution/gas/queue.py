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

import numba
import numpy as np

__all__ = ["tree_arrays", "tree_build", "tree_top", "tree_update_range"]


def tree_arrays(n):
    """(size, tree, key) for n pairs; key has one extra entry n, the padding with time ∞."""
    size = 1
    while size < n:
        size *= 2
    tree = np.empty(2 * size, dtype=np.int64)
    key = np.full(n + 1, np.inf)
    return size, tree, key


@numba.njit(cache=True, nogil=True, inline="always")
def _better(key, a, b):
    return a if key[a] <= key[b] else b


@numba.njit(cache=True, nogil=True)
def tree_build(key, tree, size, n):
    """Fill every node from the leaves (``key`` already set for all pairs)."""
    for p in range(size):
        tree[size + p] = p if p < n else n
    for node in range(size - 1, 0, -1):
        tree[node] = _better(key, tree[2 * node], tree[2 * node + 1])


@numba.njit(cache=True, nogil=True)
def tree_update_range(key, tree, size, lo, hi):
    """Recompute the ancestors of leaves lo … hi (inclusive) after their keys changed."""
    lo += size
    hi += size
    while lo > 1:
        lo >>= 1
        hi >>= 1
        for node in range(lo, hi + 1):
            tree[node] = _better(key, tree[2 * node], tree[2 * node + 1])


@numba.njit(cache=True, nogil=True, inline="always")
def tree_top(tree):
    """The pair with the earliest collision."""
    return tree[1]
