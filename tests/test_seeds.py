"""Tests of restitution.seeds: per-job streams that are the same in every process."""

import os
import subprocess
import sys

import numpy as np
import pytest

from restitution.seeds import job_seed_sequence, rng_for, spawn_key_for


def first_draws_in_subprocess(base_seed, key, hash_seed):
    code = (
        "import sys\n"
        "from restitution.seeds import rng_for\n"
        f"draws = rng_for({base_seed!r}, *{key!r}).random(3)\n"
        "print(' '.join(repr(float(d)) for d in draws))\n"
    )
    # A different PYTHONHASHSEED per process: the streams must not depend on hash().
    env = {**os.environ, "PYTHONHASHSEED": str(hash_seed)}
    completed = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True
    )
    return [float(x) for x in completed.stdout.split()]


@pytest.mark.parametrize("key", [("pbeta_mc", "4-5"), ("gas_run", "exact_10k", 3)])
def test_same_stream_in_a_fresh_process(key):
    here = rng_for(2000, *key).random(3).tolist()
    assert first_draws_in_subprocess(2000, key, hash_seed=1) == here
    assert first_draws_in_subprocess(2000, key, hash_seed=2) == here


def test_spawn_key_is_pinned():
    # Changing the derivation would silently change every result: keep it fixed.
    assert spawn_key_for("pbeta_mc", "4-5") == (11919355776870754660, 860622150805292792)
    assert spawn_key_for() == ()


def test_distinct_keys_give_distinct_streams():
    keys = [
        ("pbeta_mc", "4-5"),
        ("pbeta_mc", "1-1"),
        ("pbeta_mc",),
        ("pbeta_fit", "4-5"),
        ("4-5", "pbeta_mc"),  # order matters
        (),
    ]
    draws = {key: tuple(rng_for(1, *key).integers(0, 2**63, size=4)) for key in keys}
    assert len(set(draws.values())) == len(keys)


def test_distinct_base_seeds_give_distinct_streams():
    assert rng_for(1, "a").random() != rng_for(2, "a").random()


def test_equal_keys_give_equal_sequences():
    a = job_seed_sequence(7, "gas_run", "exact_50")
    b = job_seed_sequence(7, "gas_run", "exact_50")
    assert a.entropy == b.entropy == 7
    assert a.spawn_key == b.spawn_key
    np.testing.assert_array_equal(a.generate_state(8), b.generate_state(8))


def test_numpy_scalars_and_wildcard_strings_name_the_same_job():
    assert spawn_key_for(np.int64(4), np.float64(0.5)) == spawn_key_for(4, 0.5)
    # A wildcard value arrives as a string, the config value as an int.
    assert spawn_key_for("4") == spawn_key_for(4)


def test_generator_is_pcg64():
    assert isinstance(rng_for(0, "x").bit_generator, np.random.PCG64)


def test_numpy_integer_base_seed_is_accepted():
    assert job_seed_sequence(np.int64(3), "a").entropy == 3


@pytest.mark.parametrize("base_seed", [-1, 1.5, "3", None, True])
def test_bad_base_seed_is_refused(base_seed):
    with pytest.raises(ValueError, match="base_seed"):
        job_seed_sequence(base_seed, "a")
    with pytest.raises(ValueError, match="base_seed"):
        rng_for(base_seed, "a")


def test_seed_sequences_per_beta_keyed_by_value():
    """One stream per β, keyed by its value: inserting a β into a sweep leaves the other
    streams (and so their numbers) unchanged, and no two β share a stream."""
    from restitution.seeds import seed_sequences_per_beta

    three = seed_sequences_per_beta(7, [0.1, 1.0, 10.0], "pbeta_mc", "4/5")
    four = seed_sequences_per_beta(7, [0.1, 0.5, 1.0, 10.0], "pbeta_mc", "4/5")
    draws3 = [np.random.default_rng(s).random() for s in three]
    draws4 = [np.random.default_rng(s).random() for s in four]
    assert draws3 == [draws4[0], draws4[2], draws4[3]]
    assert len(set(draws4)) == 4
    assert three[1].spawn_key == job_seed_sequence(7, "pbeta_mc", "4/5", "1.0").spawn_key
