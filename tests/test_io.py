"""Tests of restitution.io: metadata checks, provenance, atomic netCDF and figures."""

import json
import re
import shutil
import subprocess

import matplotlib.pyplot as plt
import numpy as np
import pytest
import xarray as xr

from restitution import __version__
from restitution import io as rio

CONFIG = {"run_name": "test", "base_seed": 3, "pbeta": {"gammas": ["4/5"], "bins": 10}}


def histogram_dataset():
    beta = np.array([0.5, 1.0, 2.0])
    edges = np.linspace(0.0, 1.0, 5)
    counts = np.arange(12, dtype=np.int64).reshape(3, 4)
    return xr.Dataset(
        {
            "probability_density": (
                ("beta", "epsilon"),
                np.linspace(0.0, 1.0, 12).reshape(3, 4),
                {"units": "1", "long_name": "probability density of epsilon"},
            ),
            "counts": (
                ("beta", "epsilon"),
                counts,
                {"units": "1", "long_name": "number of collisions per bin"},
            ),
        },
        coords={
            "beta": ("beta", beta, {"units": "1", "long_name": "E_tr / T_B"}),
            "epsilon": (
                "epsilon",
                0.5 * (edges[1:] + edges[:-1]),
                {"units": "1", "long_name": "coefficient of restitution"},
            ),
        },
        attrs={"title": "test histogram"},
    )


def temp_files(directory):
    return sorted(p.name for p in directory.iterdir() if p.name.endswith(".tmp"))


def test_round_trip_keeps_values_and_metadata(tmp_path):
    ds = histogram_dataset()
    path = rio.write_dataset(ds, tmp_path / "sub" / "h.nc", config=CONFIG, seed=3)
    assert path == tmp_path / "sub" / "h.nc"
    back = rio.read_dataset(path)
    xr.testing.assert_identical(back.drop_attrs(deep=False), ds.drop_attrs(deep=False))
    for name in ["probability_density", "counts", "beta", "epsilon"]:
        assert back[name].attrs["units"] == ds[name].attrs["units"]
        assert back[name].attrs["long_name"] == ds[name].attrs["long_name"]
    assert back.attrs["title"] == "test histogram"
    assert back["counts"].dtype == np.int64


def test_write_does_not_modify_callers_dataset(tmp_path):
    ds = histogram_dataset()
    before = ds.copy(deep=True)
    rio.write_dataset(ds, tmp_path / "h.nc", config=CONFIG, seed=3)
    xr.testing.assert_identical(ds, before)


def test_numeric_data_variables_are_compressed(tmp_path):
    import netCDF4

    path = rio.write_dataset(histogram_dataset(), tmp_path / "h.nc", config=CONFIG, seed=3)
    with netCDF4.Dataset(path) as nc:
        filters = nc.variables["probability_density"].filters()
    assert filters["zlib"] and filters["complevel"] == 4


@pytest.mark.parametrize("dtype", [np.complex128, np.complex64])
def test_complex_round_trip(tmp_path, dtype):
    ds = histogram_dataset()
    amplitude = np.array([1 + 2j, -0.5j, complex(np.nan, np.inf)], dtype=dtype)
    ds["amplitude"] = ("beta", amplitude, {"units": "m", "long_name": "complex amplitude"})
    ds = ds.assign_coords(
        phase_factor=(
            "beta",
            np.exp(1j * np.arange(3)).astype(dtype),
            {"units": "1", "long_name": "e^{i phi}"},
        )
    )
    path = rio.write_dataset(ds, tmp_path / "c.nc", config=CONFIG, seed=3)

    # On disk: a float variable with a trailing (real, imag) dimension.
    with xr.open_dataset(path) as raw:
        assert raw["amplitude"].dims == ("beta", "complex")
        assert raw["amplitude"].dtype.kind == "f"
        assert raw["amplitude"].attrs["complex_encoding"] == "real_imag"

    back = rio.read_dataset(path)
    assert back["amplitude"].dtype == dtype
    assert back["amplitude"].dims == ("beta",)
    np.testing.assert_array_equal(back["amplitude"].values.real, amplitude.real)
    np.testing.assert_array_equal(back["amplitude"].values.imag, amplitude.imag)
    assert "complex_encoding" not in back["amplitude"].attrs
    assert back["amplitude"].attrs["units"] == "m"
    assert "phase_factor" in back.coords
    np.testing.assert_array_equal(back["phase_factor"].values, ds["phase_factor"].values)
    assert "complex" not in back.dims


def test_dimension_named_complex_is_refused(tmp_path):
    ds = histogram_dataset()
    ds["z"] = ("beta", np.ones(3, dtype=complex), {"units": "1", "long_name": "z"})
    ds["other"] = ("complex", np.ones(2), {"units": "1", "long_name": "clashes"})
    with pytest.raises(ValueError, match="'complex'"):
        rio.write_dataset(ds, tmp_path / "c.nc", config=CONFIG, seed=3)


@pytest.mark.parametrize(
    ("variable", "attr"),
    [
        ("probability_density", "units"),
        ("counts", "long_name"),
        ("beta", "units"),
        ("epsilon", "long_name"),
    ],
)
def test_missing_metadata_names_the_variable(tmp_path, variable, attr):
    ds = histogram_dataset()
    del ds[variable].attrs[attr]
    with pytest.raises(ValueError, match=rf"'{variable}'.*'{attr}'"):
        rio.write_dataset(ds, tmp_path / "h.nc", config=CONFIG, seed=3)
    assert not (tmp_path / "h.nc").exists()


def test_empty_units_is_missing():
    ds = histogram_dataset()
    ds["counts"].attrs["units"] = "  "
    with pytest.raises(ValueError, match="'counts'.*units=\"1\""):
        rio.check_metadata(ds)


def test_atomic_write_leaves_no_temporary_file(tmp_path):
    rio.write_dataset(histogram_dataset(), tmp_path / "h.nc", config=CONFIG, seed=3)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["h.nc"]


def test_failing_write_keeps_old_file(tmp_path, monkeypatch):
    path = tmp_path / "h.nc"
    rio.write_dataset(histogram_dataset(), path, config=CONFIG, seed=3)
    old = path.read_bytes()

    # Fails after the new file has been fully written to the temporary name.
    def broken_fsync(_path):
        raise OSError("disk full")

    monkeypatch.setattr(rio, "_fsync_file", broken_fsync)
    changed = histogram_dataset() * 2
    for name in changed.variables:
        changed[name].attrs = histogram_dataset()[name].attrs
    with pytest.raises(OSError, match="disk full"):
        rio.write_dataset(changed, path, config=CONFIG, seed=3)
    assert path.read_bytes() == old
    assert temp_files(tmp_path) == []


def test_failing_netcdf_encoding_keeps_old_file(tmp_path):
    path = tmp_path / "h.nc"
    rio.write_dataset(histogram_dataset(), path, config=CONFIG, seed=3)
    old = path.read_bytes()
    bad = histogram_dataset()
    bad["counts"].attrs["bad"] = {"a dict": "is not a netCDF attribute"}
    with pytest.raises((TypeError, ValueError)):
        rio.write_dataset(bad, path, config=CONFIG, seed=3)
    assert path.read_bytes() == old
    assert temp_files(tmp_path) == []


def test_provenance_attrs_present_and_json_decodable(tmp_path):
    seed = np.random.SeedSequence(12345, spawn_key=(7, 2**63))
    path = rio.write_dataset(
        histogram_dataset(),
        tmp_path / "h.nc",
        config=CONFIG,
        seed=seed,
        gamma="4/5",
        resolution=200,
        beta_grid=[0.5, 1.0, 2.0],
        converged=True,
    )
    attrs = rio.read_dataset(path).attrs
    for key in rio.PROVENANCE_KEYS:
        assert isinstance(attrs[key], str) and attrs[key], key
    assert attrs["restitution_version"] == __version__
    assert attrs["git_revision"] == "unknown" or re.fullmatch(
        r"[0-9a-f]{40}(\+dirty)?", attrs["git_revision"]
    )
    assert json.loads(attrs["config"]) == CONFIG
    stored_seed = json.loads(attrs["seed"])
    rebuilt = np.random.SeedSequence(stored_seed["entropy"], spawn_key=stored_seed["spawn_key"])
    np.testing.assert_array_equal(rebuilt.generate_state(4), seed.generate_state(4))
    assert attrs["numpy_version"] == np.__version__
    # Scalars stay scalars, everything else is JSON.
    assert attrs["gamma"] == "4/5"
    assert int(attrs["resolution"]) == 200
    assert json.loads(attrs["beta_grid"]) == [0.5, 1.0, 2.0]
    assert json.loads(attrs["converged"]) is True


@pytest.mark.parametrize("seed", [0, 42, [1, 2, 3], np.int64(5)])
def test_seed_forms(seed):
    attrs = rio.provenance_attrs(CONFIG, seed)
    expected = [int(s) for s in seed] if isinstance(seed, list) else int(seed)
    assert json.loads(attrs["seed"]) == expected


@pytest.mark.parametrize("seed", [-1, 1.5, "3", None, True])
def test_bad_seed_is_refused(seed):
    with pytest.raises((TypeError, ValueError), match="seed"):
        rio.provenance_attrs(CONFIG, seed)


def test_provenance_config_is_canonical_and_keeps_inf():
    a = rio.provenance_attrs({"b": 1, "a": {"y": float("inf"), "x": 2}}, 0)["config"]
    b = rio.provenance_attrs({"a": {"x": 2, "y": float("inf")}, "b": 1}, 0)["config"]
    assert a == b == '{"a":{"x":2,"y":Infinity},"b":1}'
    assert json.loads(a)["a"]["y"] == float("inf")


def test_extras_cannot_overwrite_provenance():
    with pytest.raises(ValueError, match="git_revision"):
        rio.provenance_attrs(CONFIG, 0, git_revision="something else")


def test_config_must_be_a_mapping():
    with pytest.raises(TypeError, match="mapping"):
        rio.provenance_attrs([("a", 1)], 0)


def test_written_twice_gives_identical_files(tmp_path):
    ds = histogram_dataset()
    ds["z"] = ("beta", np.array([1j, 2, 3 + 4j]), {"units": "1", "long_name": "z"})
    seed = np.random.SeedSequence(1, spawn_key=(2,))
    first = rio.write_dataset(ds, tmp_path / "a.nc", config=CONFIG, seed=seed, gamma="4/5")
    second = rio.write_dataset(ds, tmp_path / "b.nc", config=CONFIG, seed=seed, gamma="4/5")
    xr.testing.assert_identical(rio.read_dataset(first), rio.read_dataset(second))
    # No timestamps anywhere: even the bytes agree.
    assert first.read_bytes() == second.read_bytes()


def test_read_dataset_closes_the_file(tmp_path):
    path = rio.write_dataset(histogram_dataset(), tmp_path / "h.nc", config=CONFIG, seed=3)
    ds = rio.read_dataset(path)
    # Deleting the file (as a rerun would) must not disturb the loaded data.
    path.unlink()
    assert float(ds["probability_density"].sum()) == pytest.approx(6.0)


def test_git_revision_without_git_is_unknown(monkeypatch):
    monkeypatch.setenv("PATH", "")
    assert rio.git_revision() == "unknown"


def test_git_revision_format():
    revision = rio.git_revision()
    assert revision == "unknown" or re.fullmatch(r"[0-9a-f]{40}(\+dirty)?", revision)


def test_save_figure_writes_png_and_pdf_and_closes(tmp_path):
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    paths = rio.save_figure(fig, tmp_path / "figures" / "fig_2_1.png")
    assert paths == [tmp_path / "figures" / "fig_2_1.png", tmp_path / "figures" / "fig_2_1.pdf"]
    assert paths[0].read_bytes().startswith(b"\x89PNG")
    assert paths[1].read_bytes().startswith(b"%PDF")
    assert not plt.fignum_exists(fig.number)
    assert temp_files(tmp_path / "figures") == []


def test_save_figure_accepts_stem_and_is_reproducible(tmp_path):
    def draw():
        fig, ax = plt.subplots()
        ax.plot([0, 1], [1, 0])
        return fig

    first = rio.save_figure(draw(), tmp_path / "a" / "fig")
    second = rio.save_figure(draw(), tmp_path / "b" / "fig")
    assert [p.name for p in first] == ["fig.png", "fig.pdf"]
    for a, b in zip(first, second, strict=True):
        assert a.read_bytes() == b.read_bytes()


def test_blank_axes_finds_the_empty_panel_and_only_it(tmp_path):
    fig, (full, empty, nan, image) = plt.subplots(1, 4, figsize=(10, 3), layout="constrained")
    full.plot([0, 1], [0, 1], label="line")
    full.set_title("a title and ticks sit outside the panel")
    empty.set_xlabel("only labels")
    nan.plot([0, 1], [np.nan, np.nan])  # data that draw nothing
    image.imshow(np.arange(16.0).reshape(4, 4))
    rio.save_figure(fig, tmp_path / "fig.png")
    assert rio.blank_axes(tmp_path / "fig.png") == ["1:", "2:"]
    # a PNG that save_figure did not write carries no record of its axes
    plt.imsave(tmp_path / "other.png", np.zeros((4, 4)))
    with pytest.raises(ValueError, match="not written by save_figure"):
        rio.blank_axes(tmp_path / "other.png")


def test_save_figure_failure_leaves_no_temp_file(tmp_path, monkeypatch):
    fig, _ = plt.subplots()

    def broken_savefig(*args, **kwargs):
        raise RuntimeError("renderer broke")

    monkeypatch.setattr(fig, "savefig", broken_savefig)
    with pytest.raises(RuntimeError, match="renderer broke"):
        rio.save_figure(fig, tmp_path / "fig.png")
    assert list(tmp_path.iterdir()) == []
    assert not plt.fignum_exists(fig.number)


@pytest.mark.skipif(shutil.which("git") is None, reason="git is not installed")
def test_git_revision_clean_dirty_and_untracked(tmp_path, monkeypatch):
    def git(*args):
        subprocess.run(
            ["git", "-C", str(tmp_path), *args], check=True, capture_output=True, text=True
        )

    git("init", "-q")
    (tmp_path / "tracked.py").write_text("x = 1\n")
    git("add", "tracked.py")
    identity = ["-c", "user.name=t", "-c", "user.email=t@example.org", "-c", "commit.gpgsign=false"]
    git(*identity, "commit", "-q", "-m", "init")
    head = subprocess.run(
        ["git", "-C", str(tmp_path), "rev-parse", "HEAD"], capture_output=True, text=True
    ).stdout.strip()
    # Pretend the package was imported from that repository.
    monkeypatch.setattr(rio, "__file__", str(tmp_path / "io.py"))

    assert rio.git_revision() == head
    (tmp_path / "untracked.nc").write_text("results do not make the tree dirty")
    assert rio.git_revision() == head
    (tmp_path / "tracked.py").write_text("x = 2\n")
    assert rio.git_revision() == f"{head}+dirty"
