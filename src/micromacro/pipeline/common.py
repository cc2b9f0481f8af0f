"""What every stage function shares: stage seeds, perf records, a run's steady window, and reading a scene back
from an artifact."""
import numpy as np

from ..io.artifact import open_h5, read_json
from ..io.atomic import write_json
from ..io.provenance import read


def stage_seed(master, *keys):
    """Seed for one stage: numpy SeedSequence of the master seed and stage keys (stable across runs)."""
    words = [master] + [int.from_bytes(k.encode(), "little") % (2**32) for k in keys]
    return int(np.random.SeedSequence(words).generate_state(1)[0])


def perf(path, label, wall, steps, n_particles, threads, cpu=None):
    """Write the measured side of a heavy stage beside its artifact (``*.perf.json``): wall time, steps,
    particles, particle-steps/s, threads and, when given, CPU seconds."""
    record = {
        "label": label, "wall_time_s": wall, "steps": steps, "particles": n_particles,
        "particle_steps_per_s": steps * n_particles / max(wall, 1e-12), "threads": threads,
    }
    if cpu is not None:
        record["cpu_time_s"] = cpu
    write_json(path, record)


def read_provenance(path):
    """The provenance record of an artifact (HDF5 attribute or JSON key) as a dict; an unreadable
    artifact is a :class:`micromacro.io.artifact.CorruptArtifact` naming it."""
    if str(path).endswith(".json"):
        return read_json(path)["provenance"]
    with open_h5(path) as h5:
        return read(h5)


def read_window(path, cfg):
    """The steady window of a run file: its start t_from (s), the fraction ``coarse_grain.steady_from`` of a
    stage's scene keys ``cfg`` into the record (:func:`micromacro.analysis.steady.window_start`), and its
    snapshots from there: (t_from, snapshots). The file is read first, so a missing one is named."""
    from ..analysis.steady import window_start
    from ..io import runfile

    times = runfile.snapshot_times(path)
    t_from = window_start(times, cfg["coarse_grain"]["steady_from"])
    return t_from, runfile.read_snapshots(path, t_min=t_from)


def read_fields(path):
    """The time-averaged profile of a fields artifact and the start of its steady window (s)."""
    from .. import cg

    with open_h5(path) as h5:
        return cg.fields_from_h5(h5["profile"]), read(h5)["stats"]["t_from"]


def read_scene(scene_class, path, **override):
    """The scene an artifact was made with, ``scene_class.from_config`` of the ``scene`` params in its
    provenance (``override`` replaces fields), and that provenance: (scene, record)."""
    record = read_provenance(path)
    return scene_class.from_config(record["params"]["scene"], **override), record
