"""Reading and writing results: netCDF with units, long names and provenance.

Every number a figure or the scorecard shows comes from a file written by
:func:`write_dataset`. The function refuses data without ``units`` and
``long_name`` (dimensionless quantities carry ``units="1"``), stamps the file with
the configuration, the seed and the software versions that produced it, and
writes atomically so an interrupted job never leaves a truncated file where
Snakemake expects a finished one.

Files contain no timestamps: running a job twice with the same configuration and
seed gives files with the same data and attributes.

netCDF-4 has no complex type. A complex variable ``x`` is therefore stored as a
floating-point variable with an extra trailing dimension ``complex`` of length 2
(real part, imaginary part) and the attribute ``complex_encoding="real_imag"``;
:func:`read_dataset` turns it back into a complex variable.
"""

from __future__ import annotations

import json
import os
import platform
import secrets
import subprocess
from collections.abc import Mapping
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from restitution import __version__

__all__ = [
    "blank_axes",
    "check_metadata",
    "finish_axes",
    "git_revision",
    "provenance_attrs",
    "read_dataset",
    "save_figure",
    "write_dataset",
    "write_text",
]

#: Name of the trailing dimension that holds (real, imag) of complex variables.
COMPLEX_DIM = "complex"
#: Value of the ``complex_encoding`` attribute marking such a variable.
COMPLEX_ENCODING = "real_imag"

#: Global attributes set by :func:`provenance_attrs`; extras may not reuse them.
PROVENANCE_KEYS = (
    "restitution_version",
    "git_revision",
    "config",
    "seed",
    "python_version",
    "numpy_version",
    "numba_version",
)

_GIT_TIMEOUT_S = 10


# --------------------------------------------------------------------------- provenance


def _git(args: list[str], cwd: Path) -> str | None:
    """Run ``git -C cwd *args`` and return stripped stdout, or None on any failure."""
    try:
        completed = subprocess.run(
            ["git", "-C", str(cwd), *args],
            capture_output=True,
            text=True,
            timeout=_GIT_TIMEOUT_S,
            check=False,
        )
    except (OSError, subprocess.SubprocessError, ValueError):
        return None
    if completed.returncode != 0:
        return None
    return completed.stdout.strip()


def git_revision() -> str:
    """Return the git commit of the source tree this package was imported from.

    The repository is looked up from the directory of this file first (an
    editable install points into the working tree), then from the current
    working directory (e.g. a non-editable install run from a checkout).

    Returns
    -------
    str
        The full 40-character commit hash, suffixed ``+dirty`` if tracked files
        have uncommitted changes (untracked files are ignored, so pipeline
        outputs do not count), or ``"unknown"`` if git is not installed, the
        source is not in a repository, or the repository has no commit yet.

    Notes
    -----
    Never raises; each git call times out after 10 s.
    """
    try:
        candidates = [Path(__file__).resolve().parent, Path.cwd()]
    except OSError:  # the working directory may have been deleted
        candidates = [Path(__file__).resolve().parent]
    for directory in candidates:
        commit = _git(["rev-parse", "--verify", "HEAD"], directory)
        if not commit:
            continue
        status = _git(["status", "--porcelain", "--untracked-files=no"], directory)
        # If the status itself cannot be read, do not claim a clean tree.
        return commit if status == "" else f"{commit}+dirty"
    return "unknown"


def _json_default(value: Any) -> Any:
    """Make numpy scalars and arrays, paths and SeedSequences JSON-serialisable."""
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if isinstance(value, np.random.SeedSequence):
        return _seed_to_jsonable(value)
    if isinstance(value, set | frozenset):
        return sorted(value, key=repr)
    raise TypeError(
        f"cannot store a value of type {type(value).__name__} as a netCDF attribute; "
        "convert it to a number, string, list or dict first"
    )


def _to_json(value: Any) -> str:
    # sort_keys and compact separators make the string a function of the value
    # alone, so identical configurations give identical files. NaN and inf are
    # kept (as the JavaScript literals Python's json reads back): beta = inf is
    # a legitimate cold-bath setting.
    return json.dumps(value, sort_keys=True, separators=(",", ":"), default=_json_default)


def _seed_to_jsonable(seed: Any) -> Any:
    if isinstance(seed, np.random.SeedSequence):
        entropy = seed.entropy
        if isinstance(entropy, np.ndarray | list | tuple):
            entropy = [int(e) for e in entropy]
        elif entropy is not None:
            entropy = int(entropy)
        return {"entropy": entropy, "spawn_key": [int(k) for k in seed.spawn_key]}
    if isinstance(seed, bool | np.bool_):
        raise TypeError("seed must be an int, a list of ints or a SeedSequence (got a bool)")
    if isinstance(seed, int | np.integer):
        if seed < 0:
            raise ValueError(f"seed must be >= 0 (got {seed})")
        return int(seed)
    if isinstance(seed, list | tuple | np.ndarray):
        return [_seed_to_jsonable(s) for s in seed]
    raise TypeError(
        f"seed must be an int, a list of ints or a numpy SeedSequence "
        f"(got {type(seed).__name__}); use restitution.seeds.job_seed_sequence"
    )


def _attr_value(value: Any) -> Any:
    """Keep str/int/float attributes as they are, JSON-encode everything else."""
    if isinstance(value, np.generic) and not isinstance(value, np.bool_):
        value = value.item()
    # bool is an int subclass but netCDF has no boolean attribute type.
    if isinstance(value, str | int | float) and not isinstance(value, bool):
        return value
    return _to_json(value)


def _package_version(name: str) -> str:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "not installed"


def provenance_attrs(config: Mapping[str, Any], seed: Any, **extra: Any) -> dict[str, Any]:
    """Build the netCDF global attributes that record how a file was made.

    Parameters
    ----------
    config : Mapping
        The configuration the job ran with (usually the relevant part of the
        Snakemake ``config``). Stored as a JSON string with sorted keys.
    seed : int, list of int or numpy.random.SeedSequence
        The seed the job's random numbers came from. A SeedSequence is stored as
        ``{"entropy": ..., "spawn_key": [...]}``, enough to rebuild it with
        ``SeedSequence(entropy, spawn_key=spawn_key)``.
    **extra
        Further attributes. Strings, ints and floats are stored as they are;
        anything else (lists, dicts, bools, None, arrays) is JSON-encoded.

    Returns
    -------
    dict
        ``restitution_version``, ``git_revision``, ``config``, ``seed``,
        ``python_version``, ``numpy_version``, ``numba_version`` and the extras.
        No timestamps, so rerunning a job reproduces the attributes exactly.

    Raises
    ------
    TypeError
        If ``config`` is not a mapping or ``seed`` has an unsupported type.
    ValueError
        If an extra would overwrite one of the provenance attributes.
    """
    if not isinstance(config, Mapping):
        raise TypeError(
            f"config must be a mapping such as the Snakemake config dict "
            f"(got {type(config).__name__})"
        )
    clashes = sorted(set(extra) & set(PROVENANCE_KEYS))
    if clashes:
        raise ValueError(
            f"extra attributes {clashes} would overwrite provenance attributes; rename them"
        )
    attrs: dict[str, Any] = {
        "restitution_version": __version__,
        "git_revision": git_revision(),
        "config": _to_json(dict(config)),
        "seed": _to_json(_seed_to_jsonable(seed)),
        "python_version": platform.python_version(),
        "numpy_version": np.__version__,
        # importlib.metadata avoids importing numba (slow) just to read a version.
        "numba_version": _package_version("numba"),
    }
    for key, value in extra.items():
        attrs[key] = _attr_value(value)
    return attrs


# --------------------------------------------------------------------------- metadata


def check_metadata(ds: xr.Dataset) -> None:
    """Check that every data variable and coordinate says what it is.

    Parameters
    ----------
    ds : xarray.Dataset
        Dataset about to be written.

    Raises
    ------
    ValueError
        Naming the first variable that lacks a non-empty ``units`` or
        ``long_name`` attribute. Dimensionless quantities use ``units="1"``.
    """
    for kind, variables in (("data variable", ds.data_vars), ("coordinate", ds.coords)):
        for name, variable in variables.items():
            for attr in ("units", "long_name"):
                value = variable.attrs.get(attr)
                if not isinstance(value, str) or not value.strip():
                    hint = (
                        ' (use units="1" for dimensionless quantities)' if attr == "units" else ""
                    )
                    raise ValueError(
                        f"{kind} {name!r} has no {attr!r} attribute; set "
                        f"ds[{name!r}].attrs[{attr!r}] before writing{hint}"
                    )


# --------------------------------------------------------------------------- complex values


def _encode_complex(ds: xr.Dataset) -> xr.Dataset:
    """Replace complex variables by float variables with a trailing (real, imag) axis."""
    complex_names = [name for name, var in ds.variables.items() if var.dtype.kind == "c"]
    if not complex_names:
        return ds
    if COMPLEX_DIM in ds.dims:
        raise ValueError(
            f"dataset already has a dimension named {COMPLEX_DIM!r}, which is reserved for "
            "storing complex variables; rename that dimension"
        )
    out = ds.copy(deep=False)
    for name in complex_names:
        if name in ds.dims:
            raise ValueError(
                f"dimension coordinate {name!r} is complex, which netCDF cannot index; "
                "store it as a data variable or split it into real and imaginary parts"
            )
        var = ds[name].variable
        values = np.asarray(var.values)
        pair = np.stack([values.real, values.imag], axis=-1)
        attrs = {**var.attrs, "complex_encoding": COMPLEX_ENCODING}
        encoded = xr.Variable((*var.dims, COMPLEX_DIM), pair, attrs=attrs)
        if name in ds.coords:
            out = out.drop_vars(name).assign_coords({name: encoded})
        else:
            out[name] = encoded
    return out


def _decode_complex(ds: xr.Dataset) -> xr.Dataset:
    """Undo :func:`_encode_complex` for every variable marked ``complex_encoding``."""
    names = [
        name
        for name, var in ds.variables.items()
        if var.attrs.get("complex_encoding") == COMPLEX_ENCODING
    ]
    if not names:
        return ds
    out = ds.copy(deep=False)
    for name in names:
        var = ds[name].variable
        if var.dims[-1:] != (COMPLEX_DIM,) or var.shape[-1] != 2:
            raise ValueError(
                f"variable {name!r} is marked complex_encoding={COMPLEX_ENCODING!r} but does "
                f"not end in a {COMPLEX_DIM!r} dimension of length 2; the file is corrupt"
            )
        pair = np.asarray(var.values)
        # Assign real and imaginary parts separately: real + 1j * imag would turn
        # an infinite imaginary part into nan + inf j.
        values = np.empty(pair.shape[:-1], dtype=np.result_type(pair.dtype, np.complex64))
        values.real = pair[..., 0]
        values.imag = pair[..., 1]
        attrs = {k: v for k, v in var.attrs.items() if k != "complex_encoding"}
        decoded = xr.Variable(var.dims[:-1], values, attrs=attrs)
        if name in ds.coords:
            out = out.drop_vars(name).assign_coords({name: decoded})
        else:
            out[name] = decoded
    return out


def _encoding(ds: xr.Dataset) -> dict[str, dict[str, Any]]:
    # Compress numeric data variables; strings and (encoded) complex pairs are
    # left alone, and coordinates are small.
    encoding = {}
    for name, var in ds.data_vars.items():
        if var.dtype.kind in "fiu" and "complex_encoding" not in var.attrs:
            encoding[name] = {"zlib": True, "complevel": 4}
    return encoding


# --------------------------------------------------------------------------- atomic files


def _temporary_sibling(path: Path) -> Path:
    # Same directory as the target, so os.replace is an atomic rename on the
    # same file system; the leading dot hides it from globs like *.nc.
    return path.with_name(f".{path.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp")


def _fsync_file(path: Path) -> None:
    with open(path, "rb") as handle:
        os.fsync(handle.fileno())


def _fsync_directory(directory: Path) -> None:
    # Makes the rename itself durable. Not possible on every platform or file
    # system, and not needed for correctness of the rename, hence best effort.
    try:
        fd = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _unlink_quietly(path: Path) -> None:
    try:
        path.unlink()
    except FileNotFoundError:
        pass


def _replace_atomically(path: Path, write) -> None:
    """Write ``path`` through ``write(temporary_path)``: the target either keeps its old
    content or gets the complete new one (temporary sibling, fsync, rename)."""
    tmp = _temporary_sibling(path)
    try:
        write(tmp)
        _fsync_file(tmp)
        os.replace(tmp, path)
    except BaseException:
        # BaseException: an interrupted job (KeyboardInterrupt, SIGTERM turned
        # into SystemExit) must not leave temporary files behind either.
        _unlink_quietly(tmp)
        raise


def write_dataset(
    ds: xr.Dataset,
    path: str | os.PathLike[str],
    *,
    config: Mapping[str, Any],
    seed: Any,
    **extra: Any,
) -> Path:
    """Write a dataset as netCDF-4 with provenance, atomically.

    Parameters
    ----------
    ds : xarray.Dataset
        Results. Every data variable and coordinate needs ``units`` and
        ``long_name`` attributes (see :func:`check_metadata`). Complex variables
        are allowed (see the module docstring for how they are stored).
    path : str or path-like
        Target file; parent directories are created.
    config : Mapping
        Configuration of the job, stored in the ``config`` attribute.
    seed : int, list of int or numpy.random.SeedSequence
        Seed of the job, stored in the ``seed`` attribute.
    **extra
        Further global attributes (see :func:`provenance_attrs`).

    Returns
    -------
    pathlib.Path
        ``path``.

    Notes
    -----
    The file is written to a hidden temporary file next to ``path``, flushed to
    disk and then renamed onto ``path``, so ``path`` either keeps its previous
    content or holds the complete new file. The temporary file is removed if
    anything fails. Numeric data variables are zlib-compressed (level 4).
    """
    check_metadata(ds)
    path = Path(path)
    # Shallow copy, so the caller's dataset keeps its attributes untouched.
    out = _encode_complex(ds.copy(deep=False))
    out.attrs = {**ds.attrs, **provenance_attrs(config, seed, **extra)}
    path.parent.mkdir(parents=True, exist_ok=True)
    encoding = _encoding(out)
    _replace_atomically(path, lambda tmp: out.to_netcdf(tmp, engine="netcdf4", format="NETCDF4",
                                                        encoding=encoding))  # fmt: skip
    _fsync_directory(path.parent)
    return path


def write_text(text: str, path: str | os.PathLike[str]) -> Path:
    """Write a text file (UTF-8) atomically, as :func:`write_dataset` writes netCDF.

    Parameters
    ----------
    text : str
        The whole content, e.g. a CSV or Markdown table.
    path : str or path-like
        Target file; parent directories are created.

    Returns
    -------
    pathlib.Path
        ``path``, which either keeps its previous content or holds all of ``text``:
        the text goes to a hidden temporary sibling, is flushed to disk and renamed
        onto ``path``.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    _replace_atomically(path, lambda tmp: tmp.write_text(text, encoding="utf-8", newline=""))
    _fsync_directory(path.parent)
    return path


def read_dataset(path: str | os.PathLike[str]) -> xr.Dataset:
    """Read a file written by :func:`write_dataset` fully into memory.

    Parameters
    ----------
    path : str or path-like
        netCDF file.

    Returns
    -------
    xarray.Dataset
        Loaded dataset with complex variables restored. The file is closed
        before returning, so Snakemake may replace or delete it afterwards.
    """
    with xr.open_dataset(path, engine="netcdf4") as ds:
        loaded = ds.load()
    return _decode_complex(loaded)


def finish_axes(ax: Any, xlabel: str, ylabel: str, title: str, *, legend: bool = True,
                fontsize: float = 10) -> None:  # fmt: skip
    """Label a panel the way every figure of the pipeline does: axis labels, a title of
    ``fontsize`` and, if ``legend``, a frameless legend in 8 pt."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=fontsize)
    if legend:
        ax.legend(fontsize=8, frameon=False)


#: PNG text key under which :func:`save_figure` records the axes' positions.
AXES_KEY = "restitution-axes"


def save_figure(fig: Any, path: str | os.PathLike[str]) -> list[Path]:
    """Save a figure as PNG (150 dpi) and PDF, atomically, and close it.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        Figure to save.
    path : str or path-like
        The ``.png`` target (as named in the Snakemake rule) or its stem; a
        ``.pdf`` suffix is accepted too. Both ``<stem>.png`` and ``<stem>.pdf``
        are written.

    Returns
    -------
    list of pathlib.Path
        ``[<stem>.png, <stem>.pdf]``.

    Notes
    -----
    The PDF is written without a creation date, so the same figure gives the
    same file on every run. The PNG records where its axes are (text key
    ``AXES_KEY``: a JSON list of ``[label, x0, y0, x1, y1]`` in figure fractions
    from the bottom left), which :func:`blank_axes` reads.
    """
    import matplotlib.pyplot as plt

    fig.canvas.draw()  # the layout engine places the axes at the first draw
    boxes = [[ax.get_label(), *np.round(ax.get_position().extents, 5).tolist()]
             for ax in fig.axes if ax.get_visible()]  # fmt: skip

    path = Path(path)
    stem = path.with_suffix("") if path.suffix.lower() in {".png", ".pdf"} else path
    targets = [stem.with_name(stem.name + ".png"), stem.with_name(stem.name + ".pdf")]
    stem.parent.mkdir(parents=True, exist_ok=True)
    try:
        for target, options in (
            (
                targets[0],
                {"format": "png", "dpi": 150, "metadata": {AXES_KEY: json.dumps(boxes)}},
            ),  # fmt: skip
            (targets[1], {"format": "pdf", "metadata": {"CreationDate": None}}),
        ):
            # format must be explicit: the temporary name ends in .tmp.
            _replace_atomically(target, lambda tmp, options=options: fig.savefig(tmp, **options))
    finally:
        plt.close(fig)
    _fsync_directory(stem.parent)
    return targets


def blank_axes(png: str | os.PathLike[str], *, min_std: float = 1.0) -> list[str]:
    """The axes of a :func:`save_figure` PNG with nothing drawn inside them.

    Inside each recorded axes (its frame, ticks and labels shaved off by 3 % of its
    size on every side), the grey levels (0–255) must vary: a standard deviation
    below ``min_std`` means an empty panel, e.g. one whose data were all NaN or lay
    outside the limits.

    Returns
    -------
    list of str
        ``"<index>:<label>"`` of each blank axes; empty if every panel shows something.

    Raises
    ------
    ValueError
        If the PNG carries no axes record (it was not written by :func:`save_figure`).
    """
    from PIL import Image

    with Image.open(png) as image:
        if AXES_KEY not in image.text:
            raise ValueError(f"{png} has no {AXES_KEY!r} record: not written by save_figure")
        boxes = json.loads(image.text[AXES_KEY])
        grey = np.asarray(image.convert("L"), dtype=float)
    height, width = grey.shape
    blank = []
    for i, (label, x0, y0, x1, y1) in enumerate(boxes):
        dx, dy = 0.03 * (x1 - x0), 0.03 * (y1 - y0)
        cols = slice(int((x0 + dx) * width), int(np.ceil((x1 - dx) * width)))
        rows = slice(int((1 - y1 + dy) * height), int(np.ceil((1 - y0 - dy) * height)))
        inside = grey[rows, cols]
        if inside.size == 0 or inside.std() < min_std:
            blank.append(f"{i}:{label}")
    return blank
