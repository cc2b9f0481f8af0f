"""Atomic artifact writes: write to a temporary name beside the target, rename
when complete. An interrupted rule therefore never leaves a half artifact
(the rename is atomic on POSIX file systems), and Snakemake sees either no
output or a whole one.
"""
import contextlib
import json
import os
from pathlib import Path

import h5py
import numpy as np


@contextlib.contextmanager
def atomic_path(path):
    """Yield a temporary path beside ``path``; rename it onto ``path`` on success.

    On an exception the temporary file is removed and the exception re-raised.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


@contextlib.contextmanager
def atomic_h5(path):
    """Open a new HDF5 file for writing under a temporary name (see :func:`atomic_path`).

    Files are created with ``track_order`` and without timestamps
    (:func:`create_dataset` sets ``track_times=False``), so the same content gives
    the same bytes.
    """
    with atomic_path(path) as tmp:
        with h5py.File(tmp, "w", libver=("earliest", "v110"), track_order=True) as h5:
            yield h5


def create_dataset(group, name, data, **kwargs):
    """``group.create_dataset`` without timestamps (deterministic bytes)."""
    kwargs.setdefault("track_times", False)
    return group.create_dataset(name, data=np.asarray(data), **kwargs)


def _jsonable(value):
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


def write_json(path, obj):
    """Write ``obj`` as sorted, indented JSON atomically (numpy scalars/arrays allowed)."""
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(obj, indent=2, sort_keys=True, default=_jsonable) + "\n")
