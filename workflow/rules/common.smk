# Helpers shared by every stage. Included first by workflow/Snakefile.

import os
import re
from math import gcd

RUN = config["run_name"]
RESULTS = f"results/{RUN}"


wildcard_constraints:
    p=r"\d+",
    s=r"\d+",


_REGISTERED_TARGETS = []


def register_targets(targets):
    """Add a stage's final targets to `rule all`.

    Parameters
    ----------
    targets : str, path-like, iterable of those, or callable
        Paths relative to the working directory (usually under RESULTS), or a
        function ``f(wildcards) -> paths`` evaluated when the DAG is built
        (needed for targets that depend on checkpoints).
    """
    if callable(targets) or isinstance(targets, (str, os.PathLike)):
        _REGISTERED_TARGETS.append(targets)
    else:
        try:
            _REGISTERED_TARGETS.append(list(targets))
        except TypeError:
            raise TypeError(
                "register_targets() takes a path, an iterable of paths or a function "
                f"of wildcards (got {type(targets).__name__})"
            ) from None


def _flatten(entry, wildcards):
    if callable(entry):
        entry = entry(wildcards)
    if isinstance(entry, (str, os.PathLike)):
        yield os.fspath(entry)
    else:
        for item in entry:
            yield from _flatten(item, wildcards)


def all_targets(wildcards=None):
    """Return every registered target as a flat list of paths, in registration order."""
    targets = []
    for entry in _REGISTERED_TARGETS:
        for path in _flatten(entry, wildcards):
            if path not in targets:
                targets.append(path)
    return targets


_GAMMA_RE = re.compile(r"^\s*(\d+)(?:\s*/\s*(\d+))?\s*$")


def _reduced(p, s, given):
    if s == 0:
        raise ValueError(f"gamma {given!r} has a zero denominator; write it as 'p/s' with s > 0")
    g = gcd(p, s) or 1
    return p // g, s // g


def gamma_tag(gamma_str):
    """File-name tag "p-s" of a length ratio given as "p/s" or "p" (reduced: "8/10" -> "4-5")."""
    match = _GAMMA_RE.match(str(gamma_str))
    if match is None:
        raise ValueError(f"gamma {gamma_str!r} is not of the form 'p/s' or 'p' (e.g. '4/5', '1')")
    p, s = _reduced(int(match[1]), int(match[2] or 1), gamma_str)
    return f"{p}-{s}"


def gamma_from_tag(p, s=None):
    """Inverse of gamma_tag: "4-5" (or p="4", s="5" from wildcards) -> "4/5"; "1-1" -> "1"."""
    given = p if s is None else f"{p}-{s}"
    if s is None:
        parts = str(p).split("-")
        if len(parts) != 2:
            raise ValueError(f"gamma tag {p!r} is not of the form 'p-s' (e.g. '4-5')")
        p, s = parts
    try:
        p, s = _reduced(int(p), int(s), given)
    except ValueError as error:
        if "denominator" in str(error):
            raise
        raise ValueError(f"gamma tag {given!r} is not of the form 'p-s' (e.g. '4-5')") from None
    return f"{p}" if s == 1 else f"{p}/{s}"
