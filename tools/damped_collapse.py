"""Is the damped gas' end a physical inelastic collapse or floating-point round-off?

Runs the default damped gas (N = 10³, approximate rule, τ = 100, the workflow's seed of
``gas.runs.damped_1k`` and the thesis-form fit ``DEFAULT_PBETA``) in epochs of
``--epoch`` time units up to ``--t-max``, twice:

* plain: as ``simulate`` runs it, with positions near 10³ and times up to 10⁶;
* rebased: at the start of every epoch, times are shifted so that the epoch starts at
  0 and positions so that the densest cluster sits at 0, which keeps about six
  decimal digits more in the times and, where the cluster is, in the positions;
* with ``--gaps``: gaps as the state (``restitution.gas.ring.to_gaps``), which keep a
  rounding relative to each gap however small the gaps become and wherever the cluster
  sits; a rebased variant then re-bases only the clock.

When the event loop stops (inelastic collapse, or precision limit: approaching pairs
found out of order by round-off), it steps on one collision at a time and records the
last ones: gap before the collision against the float spacing of the positions, the
relative velocity, β = E_tr/T̄_B and ε. About 10 minutes on one core.

Usage (from the repository root)::

    python tools/damped_collapse.py [--t-max 1.2e6] [--epoch 1000] [--variant both]
        [--gaps] [--boost] [--trace T.npy] [--final F.npy]
"""

import argparse

import numba
import numpy as np

from restitution.gas.benchmark import DEFAULT_PBETA
from restitution.gas.ring import (
    COLLAPSE,
    COLLISION_LIMIT,
    PRECISION_LIMIT,
    RUNNING,
    gaps_at,
    init_queue,
    run_events,
    to_gaps,
)
from restitution.gas.simulation import prepare_run
from restitution.seeds import job_seed_sequence

X, LAST, V, BATH = 0, 1, 2, 3


@numba.njit
def _seed_numba(seed):
    """Seed numba's random stream (one per thread, shared by every compiled function)."""
    np.random.seed(seed)  # noqa: NPY002 (numba has only the legacy stream)


STATUS = {RUNNING: "running", COLLAPSE: "inelastic collapse", PRECISION_LIMIT: "precision limit"}
#: Gaps as the state (``--gaps``; restitution.gas.ring.to_gaps) instead of positions.
GAPS = False


def _gaps_at(run, now):
    """Every gap (i, i + 1) at ``now``, in either representation."""
    return gaps_at(run.ring, now, gaps=GAPS)


def _spacing(run, now, idx):
    """Float spacing of what the state holds for particles ``idx``: their positions,
    or their gaps."""
    s = run.ring.state
    if GAPS:
        return np.spacing(np.max(np.abs(_gaps_at(run, now)[idx])))
    return np.spacing(np.max(np.abs(s[idx, X] + s[idx, V] * (now - s[idx, LAST]))))


def _densest(gaps, width=20):
    """Index of the particle at the centre of the densest run of ``width`` gaps."""
    return int(np.argmin(np.convolve(gaps[:-1], np.ones(width), mode="same")))


def _rebase(run, now, boost=False):
    """Times shifted so that ``now`` is 0; positions so that the densest cluster is at 0;
    with ``boost``, velocities in the rest frame of that cluster (a Galilean boost: the
    rules see only relative velocities, so the dynamics is unchanged, but the cluster's
    relative velocities are no longer small differences of large numbers)."""
    state, masses = run.ring.state, run.ring.masses
    centre = _densest(_gaps_at(run, now))
    if GAPS:  # only the clock to re-base: gaps do not see translations
        state[:, LAST] -= now
        run.progress.clock[:] = 0.0
        init_queue(run.ring, run.queue, 0.0, gaps=True)
        return
    pos = state[:, X] + state[:, V] * (now - state[:, LAST])
    state[:, X] = pos - pos[centre]
    if boost:
        near = slice(max(centre - 10, 0), centre + 11)
        m = masses[np.arange(state.shape[0])[near] & 1]
        state[:, V] -= np.sum(m * state[near, V]) / np.sum(m)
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
        gap = _gaps_at(run, tc)[pair]
        spacing = _spacing(run, tc, [pair, j])
        u = state[pair, V] - state[j, V]
        mi, mj = masses[pair & 1], masses[j & 1]
        e_tr = 0.5 * mi * mj / (mi + mj) * u * u
        decay = np.exp(-ring.damping_rate * (tc - state[[pair, j], LAST]))
        bath = 0.5 * np.sum(state[[pair, j], BATH] * decay)
        step = progress._replace(max_collisions=int(progress.counters[0]) + 1,
                                 collapse_window=10**15)  # fmt: skip
        run_events(ring, queue, run.rule, run.rules, step, np.inf, gaps=GAPS)
        u_after = state[pair, V] - state[j, V]
        rows.append((tc, gap, spacing, u,
                     e_tr / bath if bath > 0 else np.inf, -u_after / u))  # fmt: skip
    return np.array(rows)


def _cluster_stats(run, now):
    """Densest cluster: velocity, median gap and |u| of its 20 pairs, and the float
    spacing of its velocities."""
    state = run.ring.state
    gaps = _gaps_at(run, now)
    c = _densest(gaps)
    near = slice(max(c - 10, 0), c + 11)
    v = state[near, V]
    return (float(np.mean(v)), float(np.median(gaps[max(c - 10, 0) : c + 10])),
            float(np.median(np.abs(np.diff(v)))), float(np.spacing(np.max(np.abs(v)))))  # fmt: skip


def _snapshot(run):
    ring, queue, progress = run.ring, run.queue, run.progress
    return [a.copy() for a in (ring.state, queue.times, queue.tree, progress.clock,
                               progress.counters, progress.beta_histogram)]  # fmt: skip


def _restore(run, saved):
    ring, queue, progress = run.ring, run.queue, run.progress
    targets = (ring.state, queue.times, queue.tree, progress.clock, progress.counters,
               progress.beta_histogram)  # fmt: skip
    for target, values in zip(targets, saved, strict=True):
        target[...] = values


def _replay(run, t_stop):
    """Replay the epoch that stopped, one collision at a time; a row per collision: time,
    pair, |u| before, β, ε, the smaller of the two neighbouring gaps after it and the
    float spacing there, and the out-of-order pairs it met (round-off)."""
    ring, queue, progress = run.ring, run.queue, run.progress
    state, masses, n = ring.state, ring.masses, ring.state.shape[0]
    rows = []
    code = COLLISION_LIMIT
    while code == COLLISION_LIMIT:
        pair, tc = int(queue.tree[1]), float(queue.times[1])
        j = (pair + 1) % n
        u = state[pair, V] - state[j, V]
        mi, mj = masses[pair & 1], masses[j & 1]
        e_tr = 0.5 * mi * mj / (mi + mj) * u * u
        decay = np.exp(-ring.damping_rate * (tc - state[[pair, j], LAST]))
        bath = 0.5 * np.sum(state[[pair, j], BATH] * decay)
        lost = int(progress.counters[3])
        step = progress._replace(max_collisions=int(progress.counters[0]) + 1)
        code = run_events(ring, queue, run.rule, run.rules, step, t_stop, gaps=GAPS)
        lost = int(progress.counters[3]) - lost if progress.counters[3] >= lost else 0
        idx = np.array([pair - 1, pair, j, (j + 1) % n]) % n
        gaps = _gaps_at(run, tc)[idx[[0, 2]]]
        rows.append((tc, pair, abs(u), e_tr / bath if bath > 0 else np.inf,
                     abs(state[pair, V] - state[j, V]) / abs(u), np.min(np.abs(gaps)),
                     _spacing(run, tc, idx), lost))  # fmt: skip
    return np.array(rows), code


def _run(rebased, t_max, epoch, boost=False, trace=None, final=False):
    """The damped run in epochs. With ``final``, numba's stream is reseeded at every
    epoch (another trajectory than without), so that the epoch that stops can be
    replayed collision by collision (:func:`_replay`); returns its rows too."""
    run = prepare_run(1000, rule="approximate", pbeta=DEFAULT_PBETA,
                      seed=job_seed_sequence(2000, "gas", "damped_1k"), initial="cold",
                      damping_time=100.0)  # fmt: skip
    if GAPS:
        to_gaps(run.ring, 0.0)
        init_queue(run.ring, run.queue, 0.0, gaps=True)
    origin = 0.0  # absolute time of the clock's zero (moves only when rebased)
    t_abs = 0.0
    code = RUNNING
    replay = None
    epoch_index = 0
    while t_abs < t_max:
        t_stop = min(t_abs + epoch, t_max)
        if final:
            saved = _snapshot(run)
            _seed_numba(10_000 + epoch_index)
        code = run_events(run.ring, run.queue, run.rule, run.rules, run.progress,
                          t_stop - origin, gaps=GAPS)  # fmt: skip
        epoch_index += 1
        if code != RUNNING:
            if final:
                stopped = int(run.progress.counters[0])
                _restore(run, saved)
                _seed_numba(10_000 + epoch_index - 1)
                replay, code = _replay(run, t_stop - origin)
                replay[:, 0] += origin
                if int(run.progress.counters[0]) != stopped:
                    raise RuntimeError("the replay did not reproduce the stop")
            break
        t_abs = t_stop
        if trace is not None:
            trace.append((t_abs, int(run.progress.counters[0]),
                          *_cluster_stats(run, t_stop - origin)))  # fmt: skip
        if rebased:
            _rebase(run, t_stop - origin, boost)
            origin = t_stop
    return run, code, origin + float(run.progress.clock[0]), replay


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--t-max", type=float, default=1.2e6)
    parser.add_argument("--epoch", type=float, default=1000.0)
    parser.add_argument("--last", type=int, default=2000)
    parser.add_argument("--variant", choices=("plain", "rebased", "both"), default="both")
    parser.add_argument(
        "--boost",
        action="store_true",
        help="rebase velocities to the densest cluster's rest frame too",
    )
    parser.add_argument("--trace", help="write the per-epoch cluster statistics here (.npy)")
    parser.add_argument(
        "--final",
        help="replay the epoch that stops collision by collision "
        "and write the rows here (.npy); reseeds every epoch",
    )
    parser.add_argument("--gaps", action="store_true",
                        help="gaps as the state (restitution.gas.ring.to_gaps); with a "
                        "rebased variant only the clock is re-based")  # fmt: skip
    args = parser.parse_args(argv)
    global GAPS
    GAPS = args.gaps
    variants = {"plain": (False,), "rebased": (True,), "both": (False, True)}[args.variant]
    for rebased in variants:
        trace = []
        run, code, stop, replay = _run(rebased, args.t_max, args.epoch, args.boost, trace,
                                       final=bool(args.final))  # fmt: skip
        if replay is not None:
            # columns: time, pair, |u|, beta, eps, smaller neighbour gap, spacing, lost
            np.save(args.final, replay)
        if args.trace:
            # columns: time, collisions, cluster velocity, median gap, median |u|, spacing
            np.save(args.trace, np.array(trace))
        name = ("rebased and boosted" if args.boost else "rebased") if rebased else "plain"
        name += ", gaps as the state" if GAPS else ""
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
