"""Reading artifacts: a missing, truncated or malformed input is named, with how to rebuild it.

Every reader of an HDF5 or JSON artifact opens it through :func:`open_h5` or
:func:`read_json`, so the error a rule stops with says which file is bad, not
only h5py's or json's message.
"""
import contextlib
import json

import h5py


class CorruptArtifact(RuntimeError):
    """An artifact that cannot be read; the message names it and how to rebuild it."""


@contextlib.contextmanager
def _reading(path):
    """Turn an OSError, ValueError or KeyError raised while reading ``path`` into :class:`CorruptArtifact`.

    Covers a missing or truncated file, one that is not HDF5, invalid JSON and a
    missing group, dataset or attribute; keep only reads of ``path`` inside.
    """
    try:
        yield
    except (OSError, ValueError, KeyError) as exc:
        reason = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc  # a KeyError's str() adds quotes
        raise CorruptArtifact(f"{path} is unreadable ({reason}): delete it and rebuild it "
                              f"(snakemake --cores 2 {path})") from exc


@contextlib.contextmanager
def open_h5(path):
    """``h5py.File(path, "r")``, read under :func:`_reading`."""
    with _reading(path), h5py.File(path, "r") as h5:
        yield h5


def read_json(path):
    """The JSON content of ``path``, read under :func:`_reading`."""
    with _reading(path), open(path) as fh:
        return json.load(fh)
