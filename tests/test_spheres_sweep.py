"""Sweeps of sphere collisions: points, summaries, the comparison with the thesis."""

import numpy as np
import pytest
import xarray as xr

from restitution.spheres import first_order
from restitution.spheres.comparison import THESIS, compare
from restitution.spheres.sweep import Point, combine, grid, run, select, summarise


def test_grid_is_the_product_and_names_are_unique():
    points = grid(model=["full", "axisymmetric"], omega_max=[15, 20], v=0.02,
                  b=[0.0], seeds=[1, 2, 3])  # fmt: skip
    assert len(points) == 2 * 2 * 3
    assert len({p.name for p in points}) == len(points)
    assert points[0].name == "full_w15_nall_v0.02_b0_r1_e1e-06_s1"
    with pytest.raises(ValueError, match="model must be"):
        Point("hertz", 15.0, 0.02)
    with pytest.raises(ValueError, match="radius_ratio must be"):
        Point("full", 15.0, 0.02, radius_ratio=0.5)


def test_the_size_ratio_is_one_material_in_the_thesis_units():
    """R₂ = 2R₁: radii 3/4 and 3/2, masses 9/16 and 9/2 (units (5.4), (5.6))."""
    radii, masses = Point("full", 20.0, 0.1, radius_ratio=2.0).geometry()
    assert radii == pytest.approx((0.75, 1.5))
    assert masses == pytest.approx((0.5625, 4.5))


@pytest.fixture(scope="module")
def oblique():
    point = Point("full", 6.0, 0.1, b=0.8, seed=3)
    return point, summarise(run(point))


def test_the_summary_balances_the_energy(oblique):
    """What the translation loses, the modes and the rotation gain (noise aside): the
    summary's energies add up to 1 − E_tr,after/E_tr,before to 1e-9."""
    _, s = oblique
    gained = float(s.vibration_kept.sum()) + float(s.rotation_kept)
    assert gained == pytest.approx(1.0 - float(s.energy_ratio), abs=1e-9)
    assert float(s.dissipation) == pytest.approx(1.0 - float(s.epsilon) ** 2)
    assert abs(float(s.energy_error)) < 1e-12
    assert -1.1 < float(s.beta) < -0.9  # frictionless: the tangential velocity is kept
    # the dominant period is that of one of the sphere's modes
    assert float(s.dominant_period.sel(sphere=1)) > 2 * np.pi / 6.0


def test_combine_and_select(oblique):
    point, s = oblique
    other = Point("full", 6.0, 0.1, b=0.8, seed=4)
    table = combine([s, s], [point, other])
    assert list(table.point.values) == [point.name, other.name]
    assert table.b.values.tolist() == [0.8, 0.8]
    assert float(select(table, [other]).epsilon[0]) == float(s.epsilon)
    with pytest.raises(KeyError, match="not in the summary"):
        select(table, [Point("full", 7.0, 0.1)])


def _table(rows):
    """A summary of synthetic points: (model, omega_max, v, b, ratio, seed, values)."""
    points, summaries = [], []
    for model, w, v, b, ratio, seed, values in rows:
        points.append(Point(model, w, v, b=b, radius_ratio=ratio, seed=seed))
        data = {k: ((), float(x), {"long_name": k, "units": "1"}) for k, x in values.items()}
        data["dominant_period"] = ("sphere", [1.0, values.get("period", 3.5)],
                                   {"long_name": "p", "units": "time"})  # fmt: skip
        summaries.append(xr.Dataset(data, coords={"sphere": [1, 2]}))
    return combine(summaries, points)


def test_comparison_means_over_seeds_and_fits_the_duration_exponent():
    eps = [0.9940, 0.9945, 0.9950]
    rows = [("full", 20.0, 0.02, 0.0, 1.0, s, dict(epsilon=e, contact_duration=7.1, beta=np.nan))
            for s, e in zip((1, 2, 3), eps, strict=True)]  # fmt: skip
    for seed in (1, 2):  # τ = 5 v^−0.2 exactly, and an off-curve point at v = 0.02
        for v in (0.02, 0.04, 0.08, 0.16):
            tau = 5.0 * v**-0.2 * (1.3 if v == 0.02 else 1.0)
            rows.append(("full", 15.0, v, 0.0, 1.0, seed,
                         dict(epsilon=0.99, contact_duration=tau, beta=np.nan)))  # fmt: skip
    rows.append(("full", 15.0, 0.1, 1.0, 1.0, 1, dict(epsilon=0.98, contact_duration=5.0,
                                                       beta=-0.999)))  # fmt: skip
    claims = compare(_table(rows))
    c = claims.sel(claim="epsilon_omega20")
    assert float(c.ours) == pytest.approx(np.mean(eps))
    assert float(c.spread) == pytest.approx(np.std(eps, ddof=1))
    assert int(c.n_values) == 3
    assert float(c.deviation) == pytest.approx((np.mean(eps) - 0.9925) / np.std(eps, ddof=1))
    e = claims.sel(claim="duration_exponent")
    assert float(e.ours) == pytest.approx(-0.2, abs=1e-12)  # v = 0.02 left out, as the thesis
    assert int(e.n_values) == 2
    assert float(claims.sel(claim="beta_grazing").ours) == pytest.approx(-0.999)
    assert "epsilon_unequal" not in claims.claim.values  # not run: not compared
    assert set(claims.claim.values) <= set(THESIS)
    assert float(claims.hertz_duration) == pytest.approx(8.23, abs=0.005)


def test_first_order_shares_of_unequal_spheres():
    """Identical spheres keep equal shares that add up to 1 − ε²; of R₂ = 2R₁ the larger,
    softer sphere takes most (its lowest mode is slow enough to follow the pulse)."""
    equal = first_order.vibrational_energy(0.1, 8.0, points=1001)
    assert equal[0] == pytest.approx(equal[1], rel=1e-12)
    eps = first_order.restitution_coefficient(0.1, 8.0, points=1001)
    assert equal.sum() == pytest.approx(1 - eps**2, rel=1e-12)
    radii = (0.75, 1.5)
    unequal = first_order.vibrational_energy(0.1, 8.0, radii=radii, points=1001)
    assert unequal[1] > 5 * unequal[0]
    assert unequal.sum() > 3 * equal.sum()
