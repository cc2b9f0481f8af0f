"""What every stage function shares: stage seeds, perf records, and reading a scene back from an artifact."""
import json

import numpy as np

from ..io.atomic import write_json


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
    """The provenance record of an artifact (HDF5 attribute or JSON key) as a dict."""
    if str(path).endswith(".json"):
        with open(path) as fh:
            return json.load(fh)["provenance"]
    import h5py

    with h5py.File(path, "r") as h5:
        return json.loads(h5.attrs["provenance"])


def read_scene(scene_class, path, **override):
    """The scene an artifact was made with, ``scene_class.from_config`` of the ``scene`` params in its
    provenance (``override`` replaces fields), and that provenance: (scene, record)."""
    record = read_provenance(path)
    return scene_class.from_config(record["params"]["scene"], **override), record
