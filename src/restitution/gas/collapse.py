"""Where the constant-ε gas collapses: a map over N and ε (thesis ch. 3.3.2).

With a fixed restitution coefficient ε < 1 a cooling one-dimensional gas can undergo an
inelastic collapse: infinitely many collisions among a few neighbours in finite time
(McNamara and Young [2]_). The thesis uses the collapse of its constant-ε runs as the
contrast to the stochastic ε of vibrating rods, which never collapses (sec. 3.3.1). Here
the constant rule is run from the thesis' cold start over a grid of N and ε, and each
run's end is recorded: reached ``t_max``, collapsed (the collision rate diverged with the
gaps shrinking, relative gaps as the state, so that round-off is told apart), stopped at
the floating-point floor, or stopped at the collision budget without a decision.

References
----------
.. [1] T. Aspelmeier, Dissertation, Göttingen (2000), sec. 3.3.
.. [2] S. McNamara and W. R. Young, "Inelastic collapse and clumping in a
   one-dimensional granular medium", Phys. Fluids A 4, 496 (1992).
"""

import numbers

import numpy as np
import xarray as xr

from ..seeds import chunk_seed_sequences
from .simulation import simulate

__all__ = ["END_STATES", "collapse_map"]

#: How a run of the map ended, by code (the ``end_state`` variable).
END_STATES = ("completed", "inelastic_collapse", "precision_limit", "collision_limit")


def collapse_map(n_particles, epsilons, *, t_max, seed, seeds=1, max_collisions=20_000_000,
                 gamma="4/5", n_modes=10):  # fmt: skip
    """Run the constant-ε gas from the cold start for every (N, ε, realisation).

    Parameters
    ----------
    n_particles : sequence of int
        N of each row (even, as :func:`restitution.gas.simulate` needs).
    epsilons : sequence of float
        The constant ε of each column, 0 < ε ≤ 1.
    t_max : float
        End time of every run (units L√(μ/T₀)/N, ch. 3.2.1).
    seed : int or numpy.random.SeedSequence
        Root seed; realisation k of every (N, ε) uses the k-th spawned stream, so the
        initial states of a row are the same for every ε.
    seeds : int
        Realisations per (N, ε).
    max_collisions : int
        Collision budget of a run: one that exhausts it is "collision_limit" (undecided).
    gamma, n_modes
        The rods' length ratio and N_mod (they set the masses and the bath, which the
        constant rule fills but never reads).

    Returns
    -------
    xarray.Dataset
        ``end_state`` (code into :data:`END_STATES`), ``collapse_time``,
        ``n_collisions`` and ``wall_time`` on (n_particles, epsilon, realisation), and
        ``collapse_fraction``, the fraction of realisations that collapsed.
    """
    n_particles = [int(n) for n in n_particles]
    epsilons = [float(e) for e in epsilons]
    if not isinstance(seeds, numbers.Integral) or seeds < 1:
        raise ValueError(f"seeds must be an integer >= 1 (got {seeds!r})")
    for eps in epsilons:
        if not 0.0 < eps <= 1.0:
            raise ValueError(f"every epsilon must lie in (0, 1] (got {eps})")
    streams = chunk_seed_sequences(seed, seeds)
    shape = (len(n_particles), len(epsilons), seeds)
    end = np.zeros(shape, np.int8)
    when = np.full(shape, np.nan)
    collisions = np.zeros(shape, np.int64)
    wall = np.zeros(shape)
    for i, n in enumerate(n_particles):
        for j, eps in enumerate(epsilons):
            for k in range(seeds):
                # Gaps as the state: a collapse then ends as "inelastic_collapse", and
                # only a round-off stop as "precision_limit" (gas.simulate).
                ds = simulate(n, rule="constant", epsilon=eps, t_max=t_max, seed=streams[k],
                              gamma=gamma, n_modes=n_modes, state="gaps", n_log_times=2,
                              n_linear_times=2, max_collisions=max_collisions,
                              log_every_s=np.inf)  # fmt: skip
                end[i, j, k] = END_STATES.index(ds.attrs["status"])
                when[i, j, k] = ds.attrs["collapse_time"]
                collisions[i, j, k] = ds.attrs["n_collisions"]
                wall[i, j, k] = ds.attrs["wall_time_s"]
    dims = ("n_particles", "epsilon", "realisation")
    one = {"units": "1"}
    states = ", ".join(f"{code}: {name}" for code, name in enumerate(END_STATES))
    return xr.Dataset(
        {
            "end_state": (dims, end, one | {"long_name": f"how the run ended ({states})"}),
            "collapse_time": (
                dims,
                when,
                {"units": "L sqrt(mu/T0)/N", "long_name": "time of the collapse (NaN: none)"},
            ),
            "n_collisions": (dims, collisions, one | {"long_name": "collisions of the run"}),
            "wall_time": (dims, wall, {"units": "s", "long_name": "wall time of the run"}),
            "collapse_fraction": (
                dims[:2],
                (end == 1).mean(axis=2),
                one | {"long_name": "fraction of the realisations that collapsed"},
            ),
        },  # fmt: skip
        coords={
            "n_particles": ("n_particles", n_particles, one | {"long_name": "N"}),
            "epsilon": ("epsilon", epsilons, one | {"long_name": "constant restitution ε"}),
            "realisation": (
                "realisation",
                np.arange(seeds),
                one | {"long_name": "realisation (spawned stream of the seed)"},
            ),
        },  # fmt: skip
        attrs={
            "t_max": float(t_max),
            "max_collisions": int(max_collisions),
            "end_states": list(END_STATES),
        },  # fmt: skip
    )
