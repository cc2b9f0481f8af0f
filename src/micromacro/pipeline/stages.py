"""The stage kinds every scene shares: packing, run, fields, steady (table and fits), figure and table.

Each is a rule function ``(inputs, outputs, params, wildcards, log, threads)``: it reads its
inputs, calls the scene's hooks (:class:`micromacro.scenes.base.Scene`) and writes its outputs
atomically with provenance. The scene is the ``scene`` wildcard (packing, run, fields, steady);
figures and tables get the function that draws or builds them from their declaration.
"""
import time

import numpy as np

from ..analysis.fitting import fit_table
from ..io import runfile
from ..io.atomic import atomic_h5, atomic_path, write_json
from ..io.provenance import attach, provenance
from ..kernels import chunks_of_runs
from ..progress import get_logger
from ..runner import clear_checkpoint, write_run
from ..scenes import SCENES
from ..scenes.base import resolve
from .common import perf, read_fields, read_provenance, read_scene, read_window, stage_seed


def _scene(wildcards):
    return SCENES[wildcards["scene"]]


def _write_snapshot_file(path, record, snap):
    with atomic_h5(path) as h5:
        attach(h5, record)
        runfile.write_box(h5, snap.box_lo, snap.box_hi, snap.periodic)
        runfile.write_particles(h5, snap)
        runfile.write_snapshot(h5, 0, snap)


def packing(inputs, outputs, params, wildcards, log=None, threads=1):
    """The scene's packing (its ``packing`` hook), seeded from the master seed and the scene's name; a named
    packing (the ``packing`` wildcard, :attr:`micromacro.scenes.base.Run.packing`) also from its name, which
    the hook gets as ``name``."""
    spec = _scene(wildcards)
    name = wildcards.get("packing")
    logger = get_logger(f"{spec.name}_packing", log)
    seed = stage_seed(params["seed"], spec.name, "packing", *([name] if name else []))
    start = time.perf_counter()
    hook = spec.hook("packing")
    rng = np.random.default_rng(seed)
    snap, stats = hook(params["scene"], rng, logger, name=name) if name else hook(params["scene"], rng, logger)
    logger.info("packing done: %s", stats)
    _write_snapshot_file(outputs["packing"], provenance(params, seed=seed, **stats), snap)
    perf(outputs["perf"], f"{spec.name}_packing{'_' + name if name else ''}", time.perf_counter() - start,
         stats["steps"], snap.n, threads)


def run(inputs, outputs, params, wildcards, log=None, threads=1):
    """One shear run (the scene's ``shear`` hook) from the last snapshot of ``inputs['start']``: the packing,
    or the run it continues; series and snapshots, checkpointed beside the output."""
    spec = _scene(wildcards)
    logger = get_logger(f"{spec.name}_run", log)
    start = runfile.read_last_snapshot(inputs["start"])
    if params["run"].get("start") is not None:
        logger.info("continued from the end state (t = %.4g s) of run %s", start.t, params["run"]["start"])
    checkpoint = outputs["run"] + ".ckpt.h5"
    with chunks_of_runs(params["chunks"]):  # the config's work split: the bytes do not depend on the threads
        sim, series, snapshots, wall, cpu, stats = spec.hook("shear")(params["scene"], params["run"], start, logger,
                                                                      checkpoint)
    write_run(outputs["run"], provenance(params, **stats), start, series, snapshots)
    clear_checkpoint(checkpoint)
    perf(outputs["perf"], f"{spec.name} {wildcards['run']}", wall, sim.step, sim.n, threads, cpu=cpu)


def fields(inputs, outputs, params, wildcards, log=None, threads=1):
    """Time-averaged coarse-grained fields of the run's steady window (the scene's ``fields`` hook, given the
    run's provenance record)."""
    from .. import cg

    spec = _scene(wildcards)
    logger = get_logger(f"{spec.name}_fields", log)
    t_from, snapshots = read_window(inputs["run"], params["scene"])
    fields = spec.hook("fields")(snapshots, params["scene"], logger, read_provenance(inputs["run"]))
    with atomic_h5(outputs["fields"]) as h5:
        attach(h5, provenance(params, t_from=t_from, n_snapshots=len(snapshots)))
        cg.fields_to_h5(h5.create_group("profile"), fields)


def steady(inputs, outputs, params, wildcards, log=None, threads=1):
    """The steady table of every run of a scene (one row per run, the scene's ``steady_row`` hook) and the
    fits of its constitutive laws (the scene's ``fits``)."""
    import pandas as pd

    spec = _scene(wildcards)
    logger = get_logger(f"{spec.name}_steady", log)
    rows = []
    for fields_path, run_path in zip(inputs["fields"], inputs["runs"]):
        scene, meta = read_scene(resolve(spec.scene), run_path)
        profile, t_from = read_fields(fields_path)
        snapshots = runfile.read_snapshots(run_path, t_min=t_from)
        row = spec.hook("steady_row")(scene, meta, profile, snapshots, runfile.read_series(run_path), t_from,
                                      params["scene"])
        logger.info("%s: %s", run_path, {k: round(float(v), 5) if np.isscalar(v) and not isinstance(v, str) else v
                                          for k, v in row.items()})
        rows.append(row)
    table = pd.DataFrame(rows)
    if spec.steady_order is not None:
        table = table.sort_values(spec.steady_order)
    with atomic_path(outputs["table"]) as tmp:
        table.to_csv(tmp, index=False, float_format="%.10g")
    write_json(outputs["fits"], {"provenance": provenance(params), "fits": fit_table(table, spec.fits, logger)})


def _config_argument(params):
    return {"cfg": params["scene"]} if "scene" in params else {}


def figure(inputs, outputs, params, wildcards, log=None, threads=1, draw=None):
    """One figure: ``draw`` (``module:function``) of the declared inputs, saved as PNG and PDF."""
    resolve(draw)(out=outputs["figure"], **inputs, **_config_argument(params))


def table(inputs, outputs, params, wildcards, log=None, threads=1, build=None):
    """One table (CSV, 6 significant digits): ``build`` (``module:function``) of the declared inputs."""
    frame = resolve(build)(**inputs, **_config_argument(params))
    with atomic_path(outputs["table"]) as tmp:
        frame.to_csv(tmp, index=False, float_format="%.6g")
