"""Provenance attached to every artifact: what made it, from which inputs.

Every stage output carries ``schema`` (the artifact's schema version) and a
``provenance`` record: the resolved parameters of the rule, their hash, the
code version (``git describe`` with a dirty flag), the versions of the
packages that computed it, the seed, and run statistics. Nothing in it is a
timestamp or a host name, so a rebuild from the same config gives the same
bytes; wall time is the one measured quantity and is stored only in the
Snakemake benchmark files and the rule log, never in an artifact.
"""
import hashlib
import json
import subprocess
from functools import lru_cache
from importlib import metadata
from pathlib import Path

PACKAGES = ("micromacro", "numpy", "numba", "scipy", "h5py", "lmfit", "pandas", "matplotlib")
SCHEMA_VERSION = 1


def canonical_json(obj):
    """JSON text with sorted keys and no whitespace: the hashing form of a config."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), default=str)


def config_hash(params):
    """SHA-256 (first 16 hex digits) of the canonical JSON of ``params``."""
    return hashlib.sha256(canonical_json(params).encode()).hexdigest()[:16]


@lru_cache(maxsize=1)
def code_version():
    """``git describe --always --dirty`` of the source tree, or the package version outside git."""
    src = Path(__file__).resolve().parents[3]
    try:
        out = subprocess.run(
            ["git", "describe", "--always", "--dirty", "--abbrev=12"],
            cwd=src, capture_output=True, text=True, timeout=10, check=True,
        )
        return out.stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "micromacro-" + metadata.version("micromacro")


@lru_cache(maxsize=1)
def package_versions():
    """Installed versions of the packages that compute artifacts."""
    return {name: metadata.version(name) for name in PACKAGES}


def provenance(params, seed=None, **stats):
    """The provenance record of one artifact (a JSON-serialisable dict).

    Parameters
    ----------
    params : dict
        Resolved parameters of the rule (config section after defaults).
    seed : int, optional
        Seed of the random generator, if the stage draws random numbers.
    **stats
        Run statistics such as ``steps`` or ``particle_steps`` (no wall times:
        they would break byte-identical rebuilds).
    """
    version = code_version()
    return {
        "schema": SCHEMA_VERSION,
        "params": params,
        "config_hash": config_hash(params),
        "code_version": version,
        "dirty": version.endswith("-dirty"),
        "packages": package_versions(),
        "seed": seed,
        "stats": stats,
    }


def attach(h5obj, record):
    """Store a provenance record on an HDF5 file or group as attributes.

    ``schema`` is a plain integer attribute; the rest is one JSON string
    attribute ``provenance`` (HDF5 attributes cannot nest).
    """
    h5obj.attrs["schema"] = record["schema"]
    h5obj.attrs["provenance"] = canonical_json(record)


def read(h5obj):
    """The provenance record stored by :func:`attach`."""
    return json.loads(h5obj.attrs["provenance"])
