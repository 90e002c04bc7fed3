"""Per-job random streams derived from the configuration, never from the clock.

Every job of the workflow gets its own :class:`numpy.random.SeedSequence`, built
from the configuration's ``base_seed`` and a key naming the job (e.g.
``("pbeta_mc", "4-5")``). The key is turned into the SeedSequence's
``spawn_key`` through SHA-256, so the stream depends only on the base seed and
the job's name: not on the clock, not on how many cores Snakemake used, not on
the order in which jobs ran, and not on Python's per-process salted ``hash()``.
Rerunning one job alone reproduces exactly the numbers it produced inside the
full run, and two different jobs never share a stream.

A job that needs several independent streams (e.g. parallel chunks) spawns them
from its own sequence with ``job_seed_sequence(...).spawn(n)``.
"""

from __future__ import annotations

import hashlib
from numbers import Integral
from typing import Any

import numpy as np

__all__ = [
    "chunk_seed_sequences",
    "job_seed_sequence",
    "rng_for",
    "seed_sequences_per_beta",
    "spawn_key_for",
]

# 64 bits per key part: collisions between distinct job names are out of reach
# (~2^-32 for 2^16 jobs) and the spawn_key stays short in the provenance attrs.
_WORD_BYTES = 8


def _canonical(part: Any) -> str:
    """String form of a key part that is the same in every process and version.

    numpy scalars are converted to Python scalars first, because their ``repr``
    changed in numpy 2 (``np.float64(0.5)``). ``str`` is used rather than
    ``repr`` so that a wildcard value ``"4"`` and a config value ``4`` name the
    same job.
    """
    if isinstance(part, np.generic):
        part = part.item()
    return str(part)


def spawn_key_for(*key: Any) -> tuple[int, ...]:
    """Map a job key to a SeedSequence ``spawn_key``.

    Parameters
    ----------
    *key
        Parts naming the job, e.g. the rule name and its wildcard values. Each
        part is converted with ``str`` (numpy scalars via ``.item()`` first).

    Returns
    -------
    tuple of int
        One 64-bit integer per part: the first 8 bytes (big-endian) of the
        SHA-256 digest of the part's UTF-8 string.
    """
    return tuple(
        int.from_bytes(
            hashlib.sha256(_canonical(part).encode("utf-8")).digest()[:_WORD_BYTES], "big"
        )
        for part in key
    )


def _check_base_seed(base_seed: Any) -> int:
    if isinstance(base_seed, bool) or not isinstance(base_seed, Integral):
        raise ValueError(
            f"base_seed must be a non-negative integer (got {base_seed!r} of type "
            f"{type(base_seed).__name__}); set base_seed in the config file"
        )
    if base_seed < 0:
        raise ValueError(
            f"base_seed must be a non-negative integer (got {base_seed}); "
            "set base_seed in the config file"
        )
    return int(base_seed)


def job_seed_sequence(base_seed: int, *key: Any) -> np.random.SeedSequence:
    """Return the SeedSequence of one job.

    Parameters
    ----------
    base_seed : int
        Non-negative base seed, ``config["base_seed"]``.
    *key
        Parts naming the job, e.g. ``("pbeta_mc", "4-5")``. Equal keys give
        equal sequences in every process; different keys give independent ones.

    Returns
    -------
    numpy.random.SeedSequence
        ``SeedSequence(base_seed, spawn_key=spawn_key_for(*key))``. Store it with
        :func:`restitution.io.write_dataset` (``seed=``) to record provenance.

    Raises
    ------
    ValueError
        If ``base_seed`` is not a non-negative integer.
    """
    return np.random.SeedSequence(_check_base_seed(base_seed), spawn_key=spawn_key_for(*key))


def rng_for(base_seed: int, *key: Any) -> np.random.Generator:
    """Return a PCG64 generator for one job.

    Parameters
    ----------
    base_seed : int
        Non-negative base seed, ``config["base_seed"]``.
    *key
        Parts naming the job (see :func:`job_seed_sequence`).

    Returns
    -------
    numpy.random.Generator
        ``Generator(PCG64(job_seed_sequence(base_seed, *key)))``.
    """
    return np.random.Generator(np.random.PCG64(job_seed_sequence(base_seed, *key)))


def seed_sequences_per_beta(base_seed: int, betas, *key: Any) -> list[np.random.SeedSequence]:
    """One independent stream per β: ``job_seed_sequence(base_seed, *key, repr(float(β)))``.

    Keyed by the value of β (not its position), so adding a β to a sweep leaves
    the streams of the others unchanged.
    """
    return [job_seed_sequence(base_seed, *key, repr(float(b))) for b in betas]


def chunk_seed_sequences(seed, n_chunks: int) -> list[np.random.SeedSequence]:
    """Independent SeedSequences for chunks 0 … n_chunks − 1 of one sampler call.

    ``seed`` is a non-negative integer or a SeedSequence (which is not mutated). Chunk i
    gets ``SeedSequence(root.entropy, spawn_key=(*root.spawn_key, i))``, so a sampler
    that draws in fixed chunks gives the same first m samples for every n ≥ m.
    """
    if isinstance(seed, np.random.SeedSequence):
        root = seed
    elif isinstance(seed, Integral) and not isinstance(seed, bool) and seed >= 0:
        root = np.random.SeedSequence(int(seed))
    else:
        raise ValueError(
            f"seed must be a non-negative integer or numpy.random.SeedSequence (got {seed!r})"
        )
    return [np.random.SeedSequence(root.entropy, spawn_key=(*root.spawn_key, i))
            for i in range(n_chunks)]  # fmt: skip
