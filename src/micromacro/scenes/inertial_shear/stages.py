"""Scenes S2 and S2b (disks or pentagons in the seed-004 cell), their stages: the hooks of the generic packing, run and steady stages, and S2's own stages (the
random close packing, the stability probes, the rigid-limit repeats, the polar fits and the extrapolation
against cost), with the pipeline's signature ``(inputs, outputs, params, wildcards, log, threads)``."""
import time

import numpy as np

from ...io import runfile
from ...io.atomic import write_json
from ...io.provenance import config_hash, provenance
from ...pipeline.common import perf, read_window, stage_seed
from ...progress import Progress, get_logger
from ...runner import drive
from . import analysis as an
from . import scene as sc


def _scene(cfg, **override):
    return sc.InertialShear.from_config(cfg, **override)


def _shear(scene, start, inertial_number, strain, cfg, logger, label, checkpoint=None):
    """One S2 shear simulation (:func:`micromacro.runner.drive`); returns (sim, series, snapshots, wall s, CPU s).

    ``cfg`` gives ``min_time``, ``samples`` and ``snapshots`` (per run); the
    snapshot cadence is a whole number of series intervals.
    """
    from ...packing import wall_gap

    sim = sc.shear_simulation(scene, start, inertial_number)
    total = int(np.ceil(sc.run_length(scene, inertial_number, strain, cfg["min_time"]) / sim.dt))
    every = max(1, total // cfg["samples"])
    snap_every = every * max(1, total // (cfg["snapshots"] * every))
    logger.info("%s: I = %g, %d particles, dt = %.4g s = t_c/%g, %d steps (series every %d, snapshots every %d)",
                label, inertial_number, sim.n, sim.dt, sim.t_c / sim.dt, total, every, snap_every)
    gap0 = wall_gap(start)
    out = drive(sim, total, every, snap_every, lambda s: sc.series_sample(s, gap0), Progress(logger, label, total, sim.n),
                checkpoint=checkpoint, key=config_hash([cfg, inertial_number, strain, label]))
    if out.resumed_at:
        logger.info("resumed from the checkpoint at step %d", out.resumed_at)
    return out.sim, out.series, out.snapshots, out.wall, out.cpu


def packing(cfg, rng, logger):
    """The dense S2 (S2b) packing between glued-grain walls (:func:`.scene.make_packing`): (snapshot, statistics)."""
    def progress(record):
        logger.info("compression: nu = %.5f, p = %.4g Pa, %d steps", record["nu"], record["p"], record["steps"])

    return sc.make_packing(_scene(cfg), rng, cfg["compression"], progress)


def shear(cfg, run, start, logger, checkpoint):
    """One S2 shear run at nominal I = ``run['inertial']`` over ``run['strain']`` from ``start`` (the packing, or
    the last snapshot of the run at the next higher I, its grains then set on the new I's linear profile):
    (simulation, series, snapshots, wall s, CPU s, statistics)."""
    scene, inertial = _scene(cfg), run["inertial"]
    sim, series, snapshots, wall, cpu = _shear(scene, start, inertial, run["strain"], cfg, logger,
                                               f"{scene.label} I{inertial:g}", checkpoint=checkpoint)
    stats = dict(inertial_number=inertial, shear_rate=scene.shear_rate(inertial), dt=sim.dt, t_c=sim.t_c,
                 steps=sim.step, particle_steps=sim.step * sim.n)
    return sim, series, snapshots, wall, cpu, stats


def steady_row(scene, meta, fields, snapshots, series, t_from, cfg):
    """The steady table's row of one run (:func:`.analysis.steady_state`)."""
    return {"I_nominal": meta["stats"]["inertial_number"],
            **an.steady_state(snapshots, fields, scene, cfg["coarse_grain"]["blocks"])}


def rcp(inputs, outputs, params, wildcards, log=None, threads=1):
    """Random close packing of S2's (S2b's) size law: isotropic frictionless compression of periodic samples,
    each sample compressed once per relaxation protocol (``rcp.relax_cycles``)."""
    cfg = params["scene"]
    scene = _scene(cfg)
    logger = get_logger(f"{scene.label}_rcp", log)
    start, samples, steps = time.perf_counter(), [], 0
    for relax in cfg["rcp"]["relax_cycles"]:
        opts = dict(cfg["compression"], relax=relax)
        for k in range(cfg["rcp"]["samples"]):
            seed = stage_seed(params["seed"], scene.label, "rcp", str(k))
            result = sc.measure_rcp(scene, cfg["rcp"]["grains"], np.random.default_rng(seed), opts)
            logger.info("relax %g t_c, sample %d (seed %d): nu(sigma_yy) = %.5f, nu_J = %.5f, B = %.4g Pa, %d steps",
                        relax, k, seed, result["nu_p"], result["nu_J"], result["bulk_modulus"], result["steps"])
            samples.append(dict(result, seed=seed, relax=relax))
            steps += result["steps"]
    summary = sc.rcp_summary(samples)
    logger.info("RCP: %s", summary)
    write_json(outputs["rcp"], {"provenance": provenance(params, steps=steps), "samples": samples, **summary})
    perf(outputs["perf"], f"{scene.label}_rcp", time.perf_counter() - start, steps, cfg["rcp"]["grains"], threads)


def probe(inputs, outputs, params, wildcards, log=None, threads=1):
    """One stability probe: the run at the probe I with κ, n_c, e from the wildcards.

    Writes the steady summary (:func:`.analysis.probe_summary`) or, when the engine refuses the run
    (:class:`micromacro.dem.StabilityError`), ``status: refused`` with the engine's diagnostics: a
    refusal is a result.
    """
    from ...dem import StabilityError

    logger = get_logger("inertial_shear_probe", log)
    cfg = params["scene"]
    kappa, n_c, e = float(wildcards["kappa"]), float(wildcards["nc"]), float(wildcards["e"])
    label = f"probe k{wildcards['kappa']}_n{wildcards['nc']}_e{wildcards['e']}"
    scene = _scene(cfg, kappa=kappa, n_c=n_c, restitution=e)
    start = runfile.read_last_snapshot(inputs["packing"])
    setting = cfg["probe"]
    record = {"kappa": kappa, "n_c": n_c, "restitution": e, "inertial_number": setting["inertial_number"]}
    try:
        sim, series, snapshots, wall, _ = _shear(scene, start, setting["inertial_number"], setting["strain"],
                                                 dict(cfg, snapshots=20), logger, label)
    except StabilityError as exc:
        logger.info("refused: %s", exc)
        record.update(status="refused", reason=exc.reason, dt_over_tc=exc.dt_over_tc, max_overlap=exc.max_overlap,
                      step=exc.step)
        wall, steps, n = 0.0, exc.step, start.n
    else:
        summary = an.probe_summary(series, snapshots, scene, cfg["coarse_grain"]["steady_from"],
                                   cfg["coarse_grain"]["blocks"])
        record.update(status="ok", dt_over_tc=sim.dt / sim.t_c, steps=sim.step, **summary)
        steps, n = sim.step, sim.n
    write_json(outputs["probe"], {"provenance": provenance(params), **record})
    perf(outputs["perf"], label, wall, steps, n, threads)


def rigid(inputs, outputs, params, wildcards, log=None, threads=1):
    """Rigid-limit check at the quasistatic end: the lowest continued run repeated at κ = ``wildcards['kappa']``.

    The repeat starts from the same state and shears the same strain at the same I as
    ``inputs['reference']`` (the study's run at its κ), and both are summarised alike
    (:func:`.analysis.probe_summary`), so the two differ in κ only.
    """
    logger = get_logger("inertial_shear_rigid", log)
    cfg = params["scene"]
    kappa, inertial = float(wildcards["kappa"]), float(params["inertial"])
    label = f"rigid-limit repeat of I{params['inertial']} at kappa {wildcards['kappa']}"
    scene = _scene(cfg, kappa=kappa)
    start = runfile.read_last_snapshot(inputs["start"])
    sim, series, snapshots, wall, _ = _shear(scene, start, inertial, params["strain"], cfg, logger, label)
    steady_from, blocks = cfg["coarse_grain"]["steady_from"], cfg["coarse_grain"]["blocks"]
    summary = an.probe_summary(series, snapshots, scene, steady_from, blocks)
    reference = an.probe_summary(runfile.read_series(inputs["reference"]),
                                 runfile.read_snapshots(inputs["reference"]), scene, steady_from, blocks)
    logger.info("kappa %g: %s; at the study's kappa %g: %s", kappa, summary, cfg["contact"]["kappa"], reference)
    write_json(outputs["probe"], {"provenance": provenance(params), "inertial_number": inertial, "kappa": kappa,
                                  "steps": sim.step, **summary,
                                  "reference": {"kappa": cfg["contact"]["kappa"], **reference}})
    perf(outputs["perf"], label, wall, sim.step, sim.n, threads)


def polar(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 004 fig. 9's data: :func:`.analysis.polar_fits` of the steady window of the runs at the smallest
    and the largest nominal I (``inputs['runs']``, in that order), each with its nominal I."""
    records = []
    for path, nominal in zip(inputs["runs"], params["inertial_numbers"]):
        _, snaps = read_window(path, params["scene"])
        records.append({"inertial_number": nominal, **an.polar_fits(snaps)})
    write_json(outputs["polar"], {"provenance": provenance(params), "runs": records})


def extrapolation(inputs, outputs, params, wildcards, log=None, threads=1):
    """The cost chart's fits: :func:`.analysis.extrapolation` of the steady table."""
    import pandas as pd

    write_json(outputs["extrapolation"], {"provenance": provenance(params),
                                          "sets": an.extrapolation(pd.read_csv(inputs["table"]))})
