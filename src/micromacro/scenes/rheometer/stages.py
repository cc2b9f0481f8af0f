"""The rheometer, its stages: the hooks of the generic packing, run, fields and steady stages, and its fits,
with the pipeline's signature ``(inputs, outputs, params, wildcards, log, threads)``."""
from pathlib import Path

import numpy as np

from ...io.atomic import write_json
from ...io.provenance import config_hash, provenance
from ...pipeline.common import read_provenance
from ...progress import Progress, get_logger
from ...runner import drive
from . import analysis as an
from . import scene as sc


def _material(cfg, name):
    return sc.Material.from_section(name, cfg["materials"][name]["properties"])


def packing(cfg, rng, logger, name):
    """A material's loose start (:func:`.scene.loose_start`): the packing ``<material>`` has ``grains`` grains
    (the material's own, or the section's), ``<material>_N<n>`` (a box-size probe) n grains; the start's solid
    fraction is the material's ``start_fraction`` or the section's."""
    material, _, size = name.partition("_N")
    grid = cfg["materials"][material]
    n = int(size) if size else grid.get("grains", cfg["grains"])
    fraction = grid.get("start_fraction", cfg["start_fraction"])
    snap = sc.loose_start(_material(cfg, material), n, fraction, rng)
    logger.info("%s: %d grains placed at random in a %s m box (solid fraction %g)", material, n,
                " x ".join(f"{L:.4g}" for L in snap.box_hi), fraction)
    return snap, {"steps": 0, "n_grains": n, "solid_fraction": fraction}


def _schedule(material, pstar, inertial, sim, cfg, every):
    """(steps per strain unit, series interval, snapshot interval, longest run) in steps, each a multiple of the
    barostat's ``every``."""
    per_strain = 1.0 / (inertial / material.time_unit(pstar) * sim.dt)
    series = every * max(1, int(round(per_strain / cfg["samples_per_strain"] / every)))
    snaps = series * max(1, int(round(per_strain / cfg["snapshots_per_strain"] / series)))
    precision = cfg["precision"]
    longest = min(precision["max_strain"] * per_strain, precision["max_particle_steps"] / sim.n)
    return per_strain, series, snaps, series * max(1, int(np.ceil(longest / series)))


def shear(cfg, run, start, logger, checkpoint):
    """One rheometer run at (p*, I) = ``run['pstar']``, ``run['inertial']`` of ``run['material']`` from ``start``
    (its loose packing, or the end state of the run it continues), under the barostat, until μ is known to its
    target precision after the detected transient (:func:`.analysis.precise_enough`) or the run's cap:
    (simulation, series, snapshots, wall s, CPU s, statistics)."""
    material = _material(cfg, run["material"])
    pstar, inertial = run["pstar"], run["inertial"]
    sim = sc.shear_simulation(material, start, pstar, inertial, cfg["max_overlap"], run.get("start") is not None)
    servo = {**cfg["servo"], **{k: run[k] for k in ("gain", "every") if k in run}}
    control = sc.barostat(material, pstar, sim, servo)
    per_strain, series_every, snap_every, total = _schedule(material, pstar, inertial, sim, cfg, control.every)
    precision = cfg["precision"]
    target = precision["target"] if inertial >= precision["slow_below"] else precision["slow_target"]
    grain_volume = an.snapshot_volume(start)
    label = f"rheometer {run['material']} p*={pstar:g} I={inertial:g}" + (f" probe {run['probe']}" if "probe" in run else "")
    logger.info("%s: %d grains, dt = t_c/%g, %.0f steps per strain unit, at most %d steps; target: sigma(mu)/mu <= %g",
                label, sim.n, sim.t_c / sim.dt, per_strain, total, target)

    def stop(series):
        return an.precise_enough(series, grain_volume, cfg["blocks"], target, precision["min_window"],
                                 material.pressure(pstar))

    out = drive(sim, total, series_every, snap_every, sc.series_sample, Progress(logger, label, total, sim.n),
                checkpoint=checkpoint, key=config_hash([cfg, run, label]), control=control, stop=stop)
    mu, err, window = an.mu_error(out.series, grain_volume, cfg["blocks"])
    logger.info("%s: stopped at step %d (strain %.3g): mu = %.5g +- %.2g over a window of %.3g strain units",
                label, out.sim.step, an.strain(out.series)[-1], mu, err, window)
    stats = dict(material=run["material"], pstar_nominal=pstar, inertial_nominal=inertial, dt=sim.dt, t_c=sim.t_c,
                 steps=out.sim.step, particle_steps=out.sim.step * sim.n, precise=bool(stop(out.series)),
                 target=target, servo=servo)
    return out.sim, out.series, out.snapshots, out.wall, out.cpu, stats


def fields(snapshots, cfg, logger, meta=None):
    """Time-averaged profile across the box (y) of the window's snapshots (kernel width and spacing in units of
    the grains' mean diameter): the homogeneity check (no shear band); the run's provenance ``meta`` is not
    needed."""
    from ... import cg

    opts, d = cfg["coarse_grain"], 2.0 * float(np.mean(snapshots[0].radius))
    height = min(s.box_hi[1] - s.box_lo[1] for s in snapshots)
    grid = snapshots[0].box_lo[1] + opts["spacing"] * d * np.arange(int(height / (opts["spacing"] * d)))
    logger.info("%d snapshots, %d profile points, %s kernel w = %g d", len(snapshots), grid.size, opts["kernel"],
                opts["width"])
    profiles = [cg.profile(s, grid, axis=1, kernel=opts["kernel"], width=opts["width"] * d) for s in snapshots]
    return cg.time_average(profiles, n_blocks=min(opts["blocks"], len(profiles)) if len(profiles) > 1 else None)


def steady_row(scene, meta, fields, snapshots, series, t_from, cfg):
    """The steady table's row of one run (:func:`.analysis.steady_state`), its nominal point and the
    homogeneity of its velocity profile (:func:`.analysis.profile_linearity`)."""
    run = meta["params"]["run"]
    material = scene.materials[run["material"]]
    row = {"material": run["material"], "dim": material.dim, "frictional": int(material.frictional),
           "probe": run.get("probe", ""),
           "pstar_nominal": run["pstar"], "I_nominal": run["inertial"]}
    row.update(an.steady_state(series, snapshots, material, run["pstar"], cfg["blocks"]))
    row.update(an.profile_linearity(fields, float(np.mean(series["gamma_dot"][-row["samples"]:]))))
    row.update(precise=meta["stats"]["precise"], target=meta["stats"]["target"],
               particle_steps=meta["stats"]["particle_steps"])
    return row


def fits(inputs, outputs, params, wildcards, log=None, threads=1):
    """The laws of every material's grid (:func:`.fits.material_fits`) from the steady table."""
    import pandas as pd

    from .fits import material_fits

    logger = get_logger("rheometer_fits", log)
    table = pd.read_csv(inputs["table"])
    reports = {}
    for name in params["scene"]["materials"]:
        reports[name] = material_fits(an.grid_rows(table, name), logger)
    write_json(outputs["fits"], {"provenance": provenance(params), "materials": reports})


def cost(inputs, outputs, params, wildcards, log=None, threads=1):
    """The cost of precision (``rheo_cost_accuracy``): along each run of ``inputs['runs']`` (the grid at
    I = 0.01 and 0.1 of the probes' material and p*), μ's error as its steady window grows, with the share of
    the run spent up to there (:func:`.analysis.error_against_window`); over box size, the box-size probes and
    their grid run at their full windows. The CPU seconds are the runs' perf records' (the figure multiplies):
    measured times stay out of artifacts, which rebuild byte for byte."""
    from ...io import runfile

    blocks = params["scene"]["blocks"]
    records = []
    for kind, runs in (("window", inputs["runs"]), ("size", inputs["sizes"])):
        for run_path in runs:
            series = runfile.read_series(run_path)
            last = runfile.read_last_snapshot(run_path)
            points = an.error_against_window(series, an.snapshot_volume(last), blocks,
                                             (0.125, 0.25, 0.5, 1.0) if kind == "window" else (1.0,))
            records.append({"kind": kind, "run": Path(run_path).stem, "params": read_provenance(run_path)["params"]["run"],
                            "grains": int(last.n), "points": points})
    write_json(outputs["cost"], {"provenance": provenance(params), "records": records})
