"""Is the damped gas' end a physical inelastic collapse or floating-point round-off?

Runs the default damped gas (N = 10³, approximate rule, τ = 100, the workflow's seed of
``gas.runs.damped_1k`` and the thesis-form fit ``DEFAULT_PBETA``) in epochs of
``--epoch`` time units up to ``--t-max``, twice:

* plain: as ``simulate`` runs it, with positions near 10³ and times up to 10⁶;
* rebased: at the start of every epoch, times are shifted so that the epoch starts at
  0 and positions so that the densest cluster sits at 0, which keeps about six
  decimal digits more in the times and, where the cluster is, in the positions.

When the event loop stops (inelastic collapse, or precision limit: approaching pairs
found out of order by round-off), it steps on one collision at a time and records the
last ones: gap before the collision against the float spacing of the positions, the
relative velocity, β = E_tr/T̄_B and ε. About 10 minutes on one core.

Usage (from the repository root)::

    python tools/damped_collapse.py [--t-max 1.2e6] [--epoch 1000] [--variant both]
"""

import argparse

import numpy as np

from restitution.gas.benchmark import DEFAULT_PBETA
from restitution.gas.ring import COLLAPSE, PRECISION_LIMIT, RUNNING, init_queue, run_events
from restitution.gas.simulation import prepare_run
from restitution.seeds import job_seed_sequence

X, LAST, V, BATH = 0, 1, 2, 3
STATUS = {RUNNING: "running", COLLAPSE: "inelastic collapse", PRECISION_LIMIT: "precision limit"}


def _rebase(run, now):
    """Times shifted so that ``now`` is 0; positions so that the densest cluster is at 0."""
    state = run.ring.state
    pos = state[:, X] + state[:, V] * (now - state[:, LAST])
    local = np.convolve(np.diff(pos), np.ones(20), mode="same")
    state[:, X] = pos - pos[np.argmin(local)]
    state[:, BATH] *= np.exp(-run.ring.damping_rate * (now - state[:, LAST]))
    state[:, LAST] = 0.0
    run.progress.clock[:] = 0.0
    init_queue(run.ring, run.queue, 0.0)


def _records(run, count):
    """Step on ``count`` collisions one by one; a row per collision."""
    ring, queue, progress = run.ring, run.queue, run.progress
    state, masses, n = ring.state, ring.masses, ring.state.shape[0]
    rows = []
    for _ in range(count):
        pair, tc = int(queue.tree[1]), float(queue.times[1])
        if not np.isfinite(tc):
            break
        j = (pair + 1) % n
        xi = state[pair, X] + state[pair, V] * (tc - state[pair, LAST])
        xj = state[j, X] + state[j, V] * (tc - state[j, LAST]) + (ring.length if j == 0 else 0)
        u = state[pair, V] - state[j, V]
        mi, mj = masses[pair & 1], masses[j & 1]
        e_tr = 0.5 * mi * mj / (mi + mj) * u * u
        decay = np.exp(-ring.damping_rate * (tc - state[[pair, j], LAST]))
        bath = 0.5 * np.sum(state[[pair, j], BATH] * decay)
        step = progress._replace(max_collisions=int(progress.counters[0]) + 1,
                                 collapse_window=10**15)  # fmt: skip
        run_events(ring, queue, run.rule, run.rules, step, np.inf)
        u_after = state[pair, V] - state[j, V]
        rows.append((tc, xj - xi, np.spacing(max(abs(xi), abs(xj))), u,
                     e_tr / bath if bath > 0 else np.inf, -u_after / u))  # fmt: skip
    return np.array(rows)


def _run(rebased, t_max, epoch):
    run = prepare_run(1000, rule="approximate", pbeta=DEFAULT_PBETA,
                      seed=job_seed_sequence(2000, "gas", "damped_1k"), initial="cold",
                      damping_time=100.0)  # fmt: skip
    origin = 0.0  # absolute time of the clock's zero (moves only when rebased)
    t_abs = 0.0
    code = RUNNING
    while t_abs < t_max:
        t_stop = min(t_abs + epoch, t_max)
        code = run_events(run.ring, run.queue, run.rule, run.rules, run.progress,
                          t_stop - origin)  # fmt: skip
        if code != RUNNING:
            break
        t_abs = t_stop
        if rebased:
            _rebase(run, t_stop - origin)
            origin = t_stop
    return run, code, origin + float(run.progress.clock[0])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--t-max", type=float, default=1.2e6)
    parser.add_argument("--epoch", type=float, default=1000.0)
    parser.add_argument("--last", type=int, default=2000)
    parser.add_argument("--variant", choices=("plain", "rebased", "both"), default="both")
    args = parser.parse_args(argv)
    variants = {"plain": (False,), "rebased": (True,), "both": (False, True)}[args.variant]
    for rebased in variants:
        run, code, stop = _run(rebased, args.t_max, args.epoch)
        name = "rebased" if rebased else "plain"
        print(f"{name}: {STATUS[code]} at t = {stop:.10g} after {int(run.progress.counters[0])} "
              f"collisions")  # fmt: skip
        if code == RUNNING:
            continue
        t, gap, spacing, u, beta, eps = _records(run, args.last).T
        print(
            f"  next {len(t)} collisions: time span {t[-1] - t[0]:.3g}, |gap| median "
            f"{np.median(np.abs(gap)):.3g}, within 10 float spacings "
            f"{np.mean(np.abs(gap) <= 10 * spacing):.3g}; |u| median {np.median(np.abs(u)):.3g}"
        )
        print(f"  beta median {np.median(beta):.3g} (quartiles {np.quantile(beta, 0.25):.3g} to "
              f"{np.quantile(beta, 0.75):.3g}); <eps^2> {np.mean(eps**2):.3f}")  # fmt: skip


if __name__ == "__main__":
    main()
