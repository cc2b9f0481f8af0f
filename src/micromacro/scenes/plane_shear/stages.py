"""Scene S1, its stages: the hooks of the generic packing, run and steady stages, and S1's own stages
(the transient of a run, the speed-vs-accuracy variants), with the pipeline's signature
``(inputs, outputs, params, wildcards, log, threads)`` (:mod:`micromacro.pipeline`)."""
import time

import numpy as np

from ...io import runfile
from ...io.atomic import atomic_h5, create_dataset, write_json
from ...io.provenance import attach, config_hash, provenance
from ...pipeline.common import perf, read_scene, stage_seed
from ...progress import Progress, get_logger
from ...analysis.steady import window_start
from ...runner import drive
from ...analysis.bulk import bulk_mask, profile_grid
from . import analysis as an
from .scene import PlaneShear, variant_config, make_packing, series_sample, shear_simulation


def packing(cfg, rng, logger):
    """The dense S1 packing between rough plates (:func:`.scene.make_packing`): (snapshot, statistics)."""
    scene = PlaneShear.from_config(cfg)
    logger.info("packing: %d grains, L = %g d, target H = %g d, P = %g Pa, kappa = %g",
                scene.n_grains(), scene.width / scene.d, scene.height / scene.d, scene.pressure, scene.kappa)

    def progress(sim):
        m = sim.measure()
        logger.info("packing t = %.4g s step %d: E_kin = %.3g J/m, contacts %d", m["t"], m["step"],
                    m["kinetic_energy"] + m["rotational_energy"], m["n_contacts"])

    sim, stats = make_packing(scene, rng, cfg["packing_time"], progress)
    return sim.snapshot(), dict(dt=sim.dt, t_c=sim.t_c, **stats)


def _shear(scene, cfg, start, paper_velocity, logger, checkpoint=None):
    """The shear run of S1 (:func:`micromacro.runner.drive`): series every ``series_every`` steps,
    snapshots every ``snapshot_every``; returns (simulation, series, snapshots, wall s, CPU s)."""
    sim = shear_simulation(scene, start, paper_velocity)
    velocity = scene.plate_velocity(paper_velocity)
    total = int(np.ceil(scene.run_duration(paper_velocity, cfg["duration"], cfg["min_strain"]) / sim.dt))
    logger.info("run V_s = %g m/s (plate %.4g m/s, nominal I = %.4g): %d grains, dt = %.4g s = t_c/%g, %d steps",
                paper_velocity, velocity, scene.inertial_number(paper_velocity), start.n, sim.dt,
                sim.t_c / sim.dt, total)
    progress = Progress(logger, f"plane_shear v{paper_velocity:g}", total, start.n)
    out = drive(sim, total, cfg["series_every"], cfg["snapshot_every"],
                lambda s: series_sample(s, scene, velocity), progress, checkpoint=checkpoint,
                key=config_hash([cfg, paper_velocity]))
    if out.resumed_at:
        logger.info("resumed from the checkpoint at step %d", out.resumed_at)
    return out.sim, out.series, out.snapshots, out.wall, out.cpu


def shear(cfg, run, start, logger, checkpoint):
    """One S1 shear run at the paper's velocity ``run['velocity']`` from the packing ``start``:
    (simulation, series, snapshots, wall s, CPU s, statistics)."""
    scene = PlaneShear.from_config(cfg)
    paper_velocity = run["velocity"]
    sim, series, snapshots, wall, cpu = _shear(scene, cfg, start, paper_velocity, logger, checkpoint)
    stats = dict(paper_velocity=paper_velocity, plate_velocity=scene.plate_velocity(paper_velocity),
                 inertial_number=scene.inertial_number(paper_velocity), dt=sim.dt, t_c=sim.t_c, steps=sim.step,
                 particle_steps=sim.step * start.n)
    return sim, series, snapshots, wall, cpu, stats


def steady_row(scene, meta, fields, snapshots, series, t_from, cfg):
    """The steady table's row of one run (:func:`.analysis.steady_rheology` over the bulk)."""
    d, opts = cfg["grains"]["diameter"], cfg["coarse_grain"]
    bulk = bulk_mask(fields.grid["y"], snapshots, 3 * opts["width"] * d + d)
    return {"V_s": meta["stats"]["paper_velocity"],
            **an.steady_rheology(fields, bulk, snapshots, series, t_from, scene, opts["blocks"])}


def _transient(scene, snapshots, run_series, velocity, opts):
    """Transient series and profiles of the snapshots of one S1 run, and its stages
    (:func:`.analysis.transient_state`, :func:`.analysis.detect_stages`)."""
    grid = profile_grid(snapshots, scene.d, opts["spacing"])
    edges = an.layer_edges(snapshots[-1], scene.d)
    rows, profiles, layers = [], [], []
    for previous, snap in zip([None] + snapshots[:-1], snapshots):
        scalars, prof, lay = an.transient_state(snap, previous, scene, velocity, grid, edges, opts)
        rows.append(scalars)
        profiles.append(prof)
        layers.append(lay)
    series = {k: np.array([r[k] for r in rows]) for k in an.TRANSIENT_SCALARS}
    series.update(an.plate_friction(run_series, series["t"]))
    series["eps_yy"] = (series["gap"] - series["gap"][0]) / series["gap"][0]
    series["layers_vx"] = np.array(layers)
    profiles = {key: np.array([p[key] for p in profiles]) for key in profiles[0]}
    return series, profiles, grid, edges, an.detect_stages(series["t"], series["dh_f"], series["exx_rate"])


def transient(inputs, outputs, params, wildcards, log=None, threads=1):
    """The transient of one S1 run, snapshot by snapshot (seed 002 figs. 2, 4–8): scalars, profiles,
    layer velocities, plate friction, the T/A/S stages detected from the data and the polar
    distributions P(θ), f_n(θ), f_t(θ) at the stage moments."""
    logger = get_logger("plane_shear_transient", log)
    opts = params["scene"]["coarse_grain"]
    scene, meta = read_scene(PlaneShear, inputs["run"])
    velocity = meta["stats"]["plate_velocity"]
    snapshots = runfile.read_snapshots(inputs["run"])
    series, profiles, grid, edges, stages = _transient(scene, snapshots, runfile.read_series(inputs["run"]),
                                                       velocity, opts)
    logger.info("%d snapshots; stages %s", len(snapshots), stages)
    with atomic_h5(outputs["transient"]) as h5:
        attach(h5, provenance(params, paper_velocity=meta["stats"]["paper_velocity"], plate_velocity=velocity,
                              inertial_number=meta["stats"]["inertial_number"], **stages))
        layers = series.pop("layers_vx")
        grp = h5.create_group("series")
        for key, value in series.items():
            create_dataset(grp, key, value)
        grp = h5.create_group("profiles")
        create_dataset(grp, "y", grid)
        for key, value in profiles.items():
            create_dataset(grp, key, value)
        create_dataset(h5, "layers/edges", edges)
        create_dataset(h5, "layers/vx", layers)
        grp = h5.create_group("polar")
        for k in an.moments(series["t"], stages):
            sub = grp.create_group(f"{k:05d}")
            sub.attrs["t"] = snapshots[k].t
            for key, value in an.polar_distributions(snapshots, k).items():
                create_dataset(sub, key, value)


def cost(inputs, outputs, params, wildcards, log=None, threads=1):
    """One speed-vs-accuracy run of S1 (``plane_shear.cost.variants[wildcards['variant']]``): its own
    packing and shear run at ``cost.velocity``, summarised by steady μ_e, a_c and the stage times;
    CPU seconds of the shear run (and of the packing) go to the perf record."""
    logger = get_logger("plane_shear_cost", log)
    name = wildcards["variant"]
    cfg = variant_config(params["scene"], params["scene"]["cost"]["variants"][name])
    scene = PlaneShear.from_config(cfg)
    paper_velocity = params["scene"]["cost"]["velocity"]
    seed = stage_seed(params["seed"], "plane_shear", "cost", name)
    cpu = time.process_time()
    sim, stats = make_packing(scene, np.random.default_rng(seed), cfg["packing_time"])
    cpu_packing = time.process_time() - cpu
    start = sim.snapshot()
    logger.info("variant %s: packing %s (%.1f CPU s)", name, stats, cpu_packing)
    sim, series, snapshots, wall, cpu_run = _shear(scene, cfg, start, paper_velocity, logger)
    series = {k: np.asarray(v) for k, v in series.items()}
    tr, _, _, _, stages = _transient(scene, snapshots, series, scene.plate_velocity(paper_velocity), cfg["coarse_grain"])
    summary = an.cost_summary(tr, stages, window_start(tr["t"], cfg["coarse_grain"]["steady_from"]), cfg["height"])
    logger.info("variant %s: %s", name, summary)
    write_json(outputs["summary"], {"provenance": provenance(params, seed=seed, dt=sim.dt, t_c=sim.t_c, steps=sim.step),
                                    "variant": name, "kappa": scene.kappa, "n_c": scene.n_c, "n_grains": stats["n_grains"],
                                    "particle_steps": sim.step * start.n, **summary})
    perf(outputs["perf"], f"plane_shear_cost {name}", wall, sim.step, start.n, threads, cpu=cpu_run)
