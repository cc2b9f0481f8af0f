"""Rule functions: one per Snakemake rule, ``(inputs, outputs, params, wildcards, log)``.

Each rule of ``rules/*.smk`` runs ``rules/scripts/rule.py``, which calls
:func:`run_rule`; that picks the function named like the rule. The functions
read their inputs, call the libraries (scenes, cg, micro, fits, figures) and
write their outputs atomically with provenance. They are what ``pytest``
tests on tiny inputs, exactly as Snakemake runs them.

Heavy rules also write a ``*.perf.json`` beside their artifact (wall time,
steps, particle-steps/s, threads): measured quantities that differ between
two runs, kept out of the artifacts so that those rebuild byte for byte.
"""
import sys
import time
import traceback

import numpy as np

from .io import runfile
from .io.artifact import open_h5, read_json
from .io.atomic import atomic_h5, atomic_path, create_dataset, write_json
from .io.provenance import attach, config_hash, provenance, read as read_provenance
from .progress import Progress, get_logger
from .runner import clear_checkpoint, drive, write_run


RULES = {}


def rule(func):
    """Register ``func`` as the function of the Snakemake rule of the same name."""
    RULES[func.__name__] = func
    return func


class RuleError(RuntimeError):
    """A rule function failed; the message names the rule and the cause."""


def run_rule(smk):
    """Call the pipeline function named ``smk.rule`` with the Snakemake job's fields.

    Any exception is logged to the rule's log and re-raised as :class:`RuleError`
    naming the rule, so the user sees which stage failed and why.
    """
    name = smk.rule
    func = RULES.get(name)
    if func is None:
        raise RuleError(f"rule {name}: no function micromacro.pipeline.{name}")
    log = smk.log[0] if len(smk.log) else None
    try:
        func(inputs=dict(smk.input.items()), outputs=dict(smk.output.items()), params=dict(smk.params.items()),
             wildcards=dict(smk.wildcards.items()), log=log, threads=smk.threads)
    except Exception as exc:
        if log is not None:
            with open(log, "a") as fh:
                traceback.print_exc(file=fh)
        raise RuleError(f"rule {name}: {type(exc).__name__}: {exc}") from exc


def _perf(path, label, wall, steps, n_particles, threads, cpu=None):
    record = {
        "label": label, "wall_time_s": wall, "steps": steps, "particles": n_particles,
        "particle_steps_per_s": steps * n_particles / max(wall, 1e-12), "threads": threads,
    }
    if cpu is not None:
        record["cpu_time_s"] = cpu
    write_json(path, record)


def _seed(master, *keys):
    """Seed for one stage: numpy SeedSequence of the master seed and stage keys (stable across runs)."""
    words = [master] + [int.from_bytes(k.encode(), "little") % (2**32) for k in keys]
    return int(np.random.SeedSequence(words).generate_state(1)[0])


# --------------------------------------------------------------------- S1: plane shear
def _provenance_of(path):
    """The provenance record of an HDF5 artifact (dict)."""
    with open_h5(path) as h5:
        return read_provenance(h5)


def _steady_fields(path):
    """The time-averaged profile of a fields artifact and the start of its steady window (s)."""
    from . import cg

    with open_h5(path) as h5:
        return cg.fields_from_h5(h5["profile"]), read_provenance(h5)["stats"]["t_from"]


@rule
def plane_shear_packing(inputs, outputs, params, wildcards, log=None, threads=1):
    """Dense S1 packing between rough plates (scenes.plane_shear.make_packing)."""
    from .scenes import plane_shear as ps

    logger = get_logger("plane_shear_packing", log)
    scene = ps.PlaneShear.from_config(params["scene"])
    seed = _seed(params["seed"], "plane_shear", "packing")
    rng = np.random.default_rng(seed)
    start = time.perf_counter()
    logger.info("packing: %d grains, L = %g d, target H = %g d, P = %g Pa, kappa = %g",
                scene.n_grains(), scene.width / scene.d, scene.height / scene.d, scene.pressure, scene.kappa)

    def progress(sim):
        m = sim.measure()
        logger.info("packing t = %.4g s step %d: E_kin = %.3g J/m, contacts %d", m["t"], m["step"],
                    m["kinetic_energy"] + m["rotational_energy"], m["n_contacts"])

    sim, stats = ps.make_packing(scene, rng, params["scene"]["packing_time"], progress)
    logger.info("packing done: %s", stats)
    snap = sim.snapshot()
    with atomic_h5(outputs["packing"]) as h5:
        attach(h5, provenance(params, seed=seed, dt=sim.dt, t_c=sim.t_c, **stats))
        runfile.write_box(h5, snap.box_lo, snap.box_hi, snap.periodic)
        runfile.write_particles(h5, snap)
        runfile.write_snapshot(h5, 0, snap)
    _perf(outputs["perf"], "plane_shear_packing", time.perf_counter() - start, stats["steps"], snap.n, threads)


def _plane_shear_shear(scene, cfg, packing, paper_velocity, logger, checkpoint=None):
    """The shear run of S1 (:func:`micromacro.runner.drive`): series every ``series_every`` steps,
    snapshots every ``snapshot_every``; returns (simulation, series, snapshots, wall s, CPU s)."""
    from .scenes import plane_shear as ps

    sim = ps.shear_simulation(scene, packing, paper_velocity)
    velocity = scene.plate_velocity(paper_velocity)
    total = int(np.ceil(scene.run_duration(paper_velocity, cfg["duration"], cfg["min_strain"]) / sim.dt))
    logger.info("run V_s = %g m/s (plate %.4g m/s, nominal I = %.4g): %d grains, dt = %.4g s = t_c/%g, %d steps",
                paper_velocity, velocity, scene.inertial_number(paper_velocity), packing.n, sim.dt,
                sim.t_c / sim.dt, total)
    progress = Progress(logger, f"plane_shear v{paper_velocity:g}", total, packing.n)
    out = drive(sim, total, cfg["series_every"], cfg["snapshot_every"],
                lambda s: ps.series_sample(s, scene, velocity), progress, checkpoint=checkpoint,
                key=config_hash([cfg, paper_velocity]))
    if out.resumed_at:
        logger.info("resumed from the checkpoint at step %d", out.resumed_at)
    return out.sim, out.series, out.snapshots, out.wall, out.cpu


@rule
def plane_shear_run(inputs, outputs, params, wildcards, log=None, threads=1):
    """One S1 shear run at the paper's velocity ``wildcards['velocity']``: series and snapshots."""
    from .scenes import plane_shear as ps

    logger = get_logger("plane_shear_run", log)
    cfg = params["scene"]
    scene = ps.PlaneShear.from_config(cfg)
    paper_velocity = float(wildcards["velocity"])
    (packing,) = runfile.read_snapshots(inputs["packing"])
    checkpoint = outputs["run"] + ".ckpt.h5"
    sim, series, snapshots, wall, cpu = _plane_shear_shear(scene, cfg, packing, paper_velocity, logger, checkpoint)
    velocity = scene.plate_velocity(paper_velocity)
    record = provenance(params, paper_velocity=paper_velocity, plate_velocity=velocity,
                        inertial_number=scene.inertial_number(paper_velocity), dt=sim.dt, t_c=sim.t_c,
                        steps=sim.step, particle_steps=sim.step * packing.n)
    write_run(outputs["run"], record, packing, series, snapshots)
    clear_checkpoint(checkpoint)
    _perf(outputs["perf"], f"plane_shear_run v{paper_velocity:g}", wall, sim.step, packing.n, threads, cpu=cpu)


@rule
def plane_shear_fields(inputs, outputs, params, wildcards, log=None, threads=1):
    """Time-averaged coarse-grained profile across the gap over the run's steady window."""
    from . import cg
    from .scenes import plane_shear as ps

    logger = get_logger("plane_shear_fields", log)
    cfg = params["scene"]
    d, opts = cfg["grains"]["diameter"], cfg["coarse_grain"]
    times = runfile.snapshot_times(inputs["run"])
    t_from = opts["steady_from"] * times[-1]
    snapshots = runfile.read_snapshots(inputs["run"], t_min=t_from)
    grid = ps.profile_grid(snapshots, d, opts["spacing"])
    logger.info("%d snapshots in t = [%.4g, %.4g] s, %d profile points, %s kernel w = %g d",
                len(snapshots), snapshots[0].t, snapshots[-1].t, grid.size, opts["kernel"], opts["width"])
    profiles = [cg.profile(s, grid, axis=1, kernel=opts["kernel"], width=opts["width"] * d) for s in snapshots]
    fields = cg.time_average(profiles, n_blocks=min(opts["blocks"], len(profiles)) if len(profiles) > 1 else None)
    with atomic_h5(outputs["fields"]) as h5:
        attach(h5, provenance(params, t_from=t_from, n_snapshots=len(snapshots)))
        cg.fields_to_h5(h5.create_group("profile"), fields)


@rule
def plane_shear_rheology(inputs, outputs, params, wildcards, log=None, threads=1):
    """Steady μ′, μ_e, μ* and I of every run in one table, each friction fitted with μ(I) (seed 002 table 2)."""
    import pandas as pd

    from .fits import fit
    from .scenes import plane_shear as ps

    logger = get_logger("plane_shear_rheology", log)
    cfg = params["scene"]
    scene_d, opts = cfg["grains"]["diameter"], cfg["coarse_grain"]
    rows = []
    for fields_path, run_path in zip(inputs["fields"], inputs["runs"]):
        meta = _provenance_of(run_path)
        scene = ps.PlaneShear.from_config(meta["params"]["scene"])
        fields, t_from = _steady_fields(fields_path)
        snapshots = runfile.read_snapshots(run_path, t_min=t_from)
        bulk = ps.bulk_mask(fields.grid["y"], snapshots, 3 * opts["width"] * scene_d + scene_d)
        row = {"V_s": meta["stats"]["paper_velocity"]}
        row.update(ps.steady_rheology(fields, bulk, snapshots, runfile.read_series(run_path), t_from, scene,
                                      opts["blocks"]))
        logger.info("V_s = %g: %s", row["V_s"], {k: round(float(v), 5) for k, v in row.items()})
        rows.append(row)
    table = pd.DataFrame(rows)
    with atomic_path(outputs["table"]) as tmp:
        table.to_csv(tmp, index=False, float_format="%.10g")
    reports = {}
    for name in ("mu_prime", "mu_e", "mu_star"):
        err = table.get(name + "_err")
        yerr = err.to_numpy() if err is not None and np.all(np.isfinite(err)) and np.all(err > 0) else None
        report = fit("mu_I", table["I"].to_numpy(), table[name].to_numpy(), yerr=yerr,
                     columns={"x": ["I"], "y": name, "yerr": None if yerr is None else name + "_err"})
        logger.info("%s: %s", name, report.summary())
        reports[name] = report.to_dict()
    write_json(outputs["fits"], {"provenance": provenance(params), "fits": reports})


def _plane_shear_transient(scene, snapshots, run_series, velocity, opts):
    """Transient series and profiles of the snapshots of one S1 run, and its stages
    (:func:`micromacro.scenes.plane_shear.transient_state`, ``detect_stages``)."""
    from .scenes import plane_shear as ps

    grid = ps.profile_grid(snapshots, scene.d, opts["spacing"])
    edges = ps.layer_edges(snapshots[-1], scene.d)
    rows, profiles, layers = [], [], []
    for previous, snap in zip([None] + snapshots[:-1], snapshots):
        scalars, prof, lay = ps.transient_state(snap, previous, scene, velocity, grid, edges, opts)
        rows.append(scalars)
        profiles.append(prof)
        layers.append(lay)
    series = {k: np.array([r[k] for r in rows]) for k in ps.TRANSIENT_SCALARS}
    series.update(ps.plate_friction(run_series, series["t"]))
    series["eps_yy"] = (series["gap"] - series["gap"][0]) / series["gap"][0]
    series["layers_vx"] = np.array(layers)
    profiles = {key: np.array([p[key] for p in profiles]) for key in profiles[0]}
    return series, profiles, grid, edges, ps.detect_stages(series["t"], series["dh_f"], series["exx_rate"])


@rule
def plane_shear_transient(inputs, outputs, params, wildcards, log=None, threads=1):
    """The transient of one S1 run, snapshot by snapshot (seed 002 figs. 2, 4–8): scalars, profiles,
    layer velocities, plate friction, the T/A/S stages detected from the data and the polar
    distributions P(θ), f_n(θ), f_t(θ) at the stage moments."""
    from .scenes import plane_shear as ps

    logger = get_logger("plane_shear_transient", log)
    opts = params["scene"]["coarse_grain"]
    meta = _provenance_of(inputs["run"])
    scene = ps.PlaneShear.from_config(meta["params"]["scene"])
    velocity = meta["stats"]["plate_velocity"]
    snapshots = runfile.read_snapshots(inputs["run"])
    series, profiles, grid, edges, stages = _plane_shear_transient(scene, snapshots, runfile.read_series(inputs["run"]),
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
        for k in ps.moments(series["t"], stages):
            sub = grp.create_group(f"{k:05d}")
            sub.attrs["t"] = snapshots[k].t
            for key, value in ps.polar_distributions(snapshots, k).items():
                create_dataset(sub, key, value)


@rule
def s1_fig13_mu_I(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 002 fig. 13: steady μ′, μ_e, μ* against I with their μ(I) fits."""
    from .figures import s1

    s1.fig13_mu_I(inputs["table"], inputs["fits"], outputs["figure"])


# --------------------------------------------------------------------- S2: inertial shear (seed 004)
def _s2_scene(params, **override):
    from .scenes import inertial_shear as s2

    return s2.InertialShear.from_config(params["scene"], **override)


def _s2_reference(params):
    """The study's κ, n_c and e: the reference probe's (from the ``contact`` and ``integration`` keys)."""
    cfg = params["scene"]
    return {"kappa": cfg["contact"]["kappa"], "n_c": cfg["integration"]["n_c"],
            "restitution": cfg["contact"]["restitution"]}


@rule
def inertial_shear_rcp(inputs, outputs, params, wildcards, log=None, threads=1):
    """Random close packing of S2's size law: isotropic frictionless compression of periodic samples,
    each sample compressed once per relaxation protocol (``rcp.relax_cycles``)."""
    from .scenes import inertial_shear as s2

    logger = get_logger("inertial_shear_rcp", log)
    cfg = params["scene"]
    scene = _s2_scene(params)
    start, samples, steps = time.perf_counter(), [], 0
    for relax in cfg["rcp"]["relax_cycles"]:
        opts = dict(cfg["compression"], relax=relax)
        for k in range(cfg["rcp"]["samples"]):
            seed = _seed(params["seed"], "inertial_shear", "rcp", str(k))
            result = s2.measure_rcp(scene, cfg["rcp"]["grains"], np.random.default_rng(seed), opts)
            logger.info("relax %g t_c, sample %d (seed %d): nu(sigma_yy) = %.5f, nu_J = %.5f, B = %.4g Pa, %d steps",
                        relax, k, seed, result["nu_p"], result["nu_J"], result["bulk_modulus"], result["steps"])
            samples.append(dict(result, seed=seed, relax=relax))
            steps += result["steps"]
    summary = s2.rcp_summary(samples)
    logger.info("RCP: %s", summary)
    write_json(outputs["rcp"], {"provenance": provenance(params, steps=steps), "samples": samples, **summary})
    _perf(outputs["perf"], "inertial_shear_rcp", time.perf_counter() - start, steps, cfg["rcp"]["grains"], threads)


@rule
def inertial_shear_packing(inputs, outputs, params, wildcards, log=None, threads=1):
    """Dense S2 packing between glued-grain walls (scenes.inertial_shear.make_packing)."""
    from .scenes import inertial_shear as s2

    logger = get_logger("inertial_shear_packing", log)
    scene = _s2_scene(params)
    seed = _seed(params["seed"], "inertial_shear", "packing")
    start = time.perf_counter()

    def progress(record):
        logger.info("compression: nu = %.5f, p = %.4g Pa, %d steps", record["nu"], record["p"], record["steps"])

    snap, stats = s2.make_packing(scene, np.random.default_rng(seed), params["scene"]["compression"], progress)
    logger.info("packing done: %s", stats)
    with atomic_h5(outputs["packing"]) as h5:
        attach(h5, provenance(params, seed=seed, **stats))
        runfile.write_box(h5, snap.box_lo, snap.box_hi, snap.periodic)
        runfile.write_particles(h5, snap)
        runfile.write_snapshot(h5, 0, snap)
    _perf(outputs["perf"], "inertial_shear_packing", time.perf_counter() - start, stats["steps"], snap.n, threads)


def _s2_shear(scene, packing, inertial_number, strain, cfg, logger, label, model=None, checkpoint=None):
    """Run one S2 shear simulation (:func:`micromacro.runner.drive`); returns (sim, series, snapshots, wall time).

    ``cfg`` gives ``min_time``, ``samples`` and ``snapshots`` (per run); the
    snapshot cadence is a whole number of series intervals.
    """
    from .packing import wall_gap
    from .scenes import inertial_shear as s2

    sim = s2.shear_simulation(scene, packing, inertial_number, model)
    total = int(np.ceil(s2.run_length(scene, inertial_number, strain, cfg["min_time"]) / sim.dt))
    every = max(1, total // cfg["samples"])
    snap_every = every * max(1, total // (cfg["snapshots"] * every))
    logger.info("%s: I = %g, %d particles, dt = %.4g s = t_c/%g, %d steps (series every %d, snapshots every %d)",
                label, inertial_number, sim.n, sim.dt, sim.t_c / sim.dt, total, every, snap_every)
    gap0 = wall_gap(packing)
    out = drive(sim, total, every, snap_every, lambda s: s2.series_sample(s, gap0), Progress(logger, label, total, sim.n),
                checkpoint=checkpoint, key=config_hash([cfg, inertial_number, strain, label]))
    if out.resumed_at:
        logger.info("resumed from the checkpoint at step %d", out.resumed_at)
    return out.sim, out.series, out.snapshots, out.wall


@rule
def inertial_shear_run(inputs, outputs, params, wildcards, log=None, threads=1):
    """One S2 shear run at nominal I = ``wildcards['inertial']`` over ``params['strain']``: series and snapshots.

    ``inputs['start']`` is the packing, or for a continued run (``params['start']``,
    :func:`micromacro.config.s2_runs`) the run at the next higher I, whose last
    snapshot it starts from: its grains on the new I's linear profile.
    """
    logger = get_logger("inertial_shear_run", log)
    cfg = params["scene"]
    scene = _s2_scene(params)
    inertial = float(wildcards["inertial"])
    start = runfile.read_last_snapshot(inputs["start"])
    if params["start"] is not None:
        logger.info("continued from the end state (t = %.4g s) of the run at I = %s", start.t, params["start"])
    checkpoint = outputs["run"] + ".ckpt.h5"
    sim, series, snapshots, wall = _s2_shear(scene, start, inertial, params["strain"], cfg, logger,
                                             f"inertial_shear I{wildcards['inertial']}", checkpoint=checkpoint)
    record = provenance(params, inertial_number=inertial, shear_rate=scene.shear_rate(inertial), dt=sim.dt,
                        t_c=sim.t_c, steps=sim.step, particle_steps=sim.step * sim.n)
    write_run(outputs["run"], record, start, series, snapshots)
    clear_checkpoint(checkpoint)
    _perf(outputs["perf"], f"inertial_shear_run I{inertial:g}", wall, sim.step, sim.n, threads)


@rule
def inertial_shear_probe(inputs, outputs, params, wildcards, log=None, threads=1):
    """One stability probe: the run at the probe I with κ, n_c, e from the wildcards.

    Writes the steady summary (:func:`micromacro.scenes.inertial_shear.probe_summary`)
    or, when the engine refuses the run (:class:`micromacro.dem.StabilityError`),
    ``status: refused`` with the engine's diagnostics: a refusal is a result.
    """
    from .dem import StabilityError
    from .scenes import inertial_shear as s2

    logger = get_logger("inertial_shear_probe", log)
    cfg = params["scene"]
    kappa, n_c, e = float(wildcards["kappa"]), float(wildcards["nc"]), float(wildcards["e"])
    label = f"probe k{wildcards['kappa']}_n{wildcards['nc']}_e{wildcards['e']}"
    scene = _s2_scene(params, kappa=kappa, n_c=n_c, restitution=e)
    (packing,) = runfile.read_snapshots(inputs["packing"])
    probe = cfg["probe"]
    record = {"kappa": kappa, "n_c": n_c, "restitution": e, "inertial_number": probe["inertial_number"]}
    try:
        sim, series, snapshots, wall = _s2_shear(scene, packing, probe["inertial_number"], probe["strain"],
                                                 dict(cfg, snapshots=20), logger, label)
    except StabilityError as exc:
        logger.info("refused: %s", exc)
        record.update(status="refused", reason=exc.reason, dt_over_tc=exc.dt_over_tc, max_overlap=exc.max_overlap,
                      step=exc.step)
        wall, steps, n = 0.0, exc.step, packing.n
    else:
        summary = s2.probe_summary(series, snapshots, scene, cfg["coarse_grain"]["steady_from"],
                                   cfg["coarse_grain"]["blocks"])
        record.update(status="ok", dt_over_tc=sim.dt / sim.t_c, steps=sim.step, **summary)
        steps, n = sim.step, sim.n
    write_json(outputs["probe"], {"provenance": provenance(params), **record})
    _perf(outputs["perf"], label, wall, steps, n, threads)


@rule
def inertial_shear_rigid(inputs, outputs, params, wildcards, log=None, threads=1):
    """Rigid-limit check at the quasistatic end: the lowest continued run repeated at κ = ``wildcards['kappa']``.

    The repeat starts from the same state and shears the same strain at the same I
    as ``inputs['reference']`` (the study's run at its κ), and both are summarised
    alike (:func:`micromacro.scenes.inertial_shear.probe_summary`), so the two differ
    in κ only.
    """
    from .scenes import inertial_shear as s2

    logger = get_logger("inertial_shear_rigid", log)
    cfg = params["scene"]
    kappa, inertial = float(wildcards["kappa"]), float(params["inertial"])
    label = f"rigid-limit repeat of I{params['inertial']} at kappa {wildcards['kappa']}"
    scene = _s2_scene(params, kappa=kappa)
    start = runfile.read_last_snapshot(inputs["start"])
    sim, series, snapshots, wall = _s2_shear(scene, start, inertial, params["strain"], cfg, logger, label)
    steady_from, blocks = cfg["coarse_grain"]["steady_from"], cfg["coarse_grain"]["blocks"]
    summary = s2.probe_summary(series, snapshots, scene, steady_from, blocks)
    reference = s2.probe_summary(runfile.read_series(inputs["reference"]), runfile.read_snapshots(inputs["reference"]),
                                 scene, steady_from, blocks)
    logger.info("kappa %g: %s; at the study's kappa %g: %s", kappa, summary, cfg["contact"]["kappa"], reference)
    write_json(outputs["probe"], {"provenance": provenance(params), "inertial_number": inertial, "kappa": kappa,
                                  "steps": sim.step, **summary,
                                  "reference": {"kappa": cfg["contact"]["kappa"], **reference}})
    _perf(outputs["perf"], label, wall, sim.step, sim.n, threads)


@rule
def inertial_shear_fields(inputs, outputs, params, wildcards, log=None, threads=1):
    """Time-averaged profile across the gap over the steady window: the coarse-graining of S1."""
    plane_shear_fields(inputs, outputs, params, wildcards, log, threads)


@rule
def inertial_shear_steady(inputs, outputs, params, wildcards, log=None, threads=1):
    """Steady rheology and microstructure of every S2 run, the fits of eqs. 10–11, and table 1."""
    import pandas as pd

    from .fits import fit
    from .scenes import inertial_shear as s2

    logger = get_logger("inertial_shear_steady", log)
    opts = params["scene"]["coarse_grain"]
    rows = []
    for fields_path, run_path in zip(inputs["fields"], inputs["runs"]):
        meta = _provenance_of(run_path)
        scene = s2.InertialShear.from_config(meta["params"]["scene"])
        fields, t_from = _steady_fields(fields_path)
        snapshots = runfile.read_snapshots(run_path, t_min=t_from)
        row = {"I_nominal": meta["stats"]["inertial_number"]}
        row.update(s2.steady_state(snapshots, fields, scene, opts["blocks"]))
        logger.info("I = %g: %s", row["I_nominal"], {k: round(float(v), 5) for k, v in row.items()})
        rows.append(row)
    table = pd.DataFrame(rows).sort_values("I_nominal")
    with atomic_path(outputs["table"]) as tmp:
        table.to_csv(tmp, index=False, float_format="%.10g")
    reports = {}
    # z* is fitted as z*/4 (its isostatic value) with the form of eq. 11, whose nu0 is a fraction
    for name, law, scale in (("mu", "mu_power", 1), ("sin_phi_star", "mu_power", 1), ("nu", "nu_power", 1),
                             ("z_star", "nu_power", 4)):
        err = table[name + "_err"].to_numpy() / scale
        yerr = err if np.all(np.isfinite(err)) and np.all(err > 0) else None
        report = fit(law, table["I"].to_numpy(), table[name].to_numpy() / scale, yerr=yerr,
                     columns={"x": ["I"], "y": f"{name}/{scale}", "yerr": None if yerr is None else name + "_err"})
        logger.info("%s: %s", name, report.summary())
        reports[name] = report.to_dict()
    write_json(outputs["fits"], {"provenance": provenance(params), "fits": reports})
    with atomic_path(outputs["angles"]) as tmp:
        s2.table1(table).to_csv(tmp, index=False, float_format="%.6g")


@rule
def inertial_shear_compare(inputs, outputs, params, wildcards, log=None, threads=1):
    """``s2_vs_paper.csv``: every number seed 004 reports for disks against this study's."""
    import pandas as pd

    from .scenes import inertial_shear as s2

    fits, rcp = read_json(inputs["fits"])["fits"], read_json(inputs["rcp"])
    probes = [read_json(path) for path in inputs["probes"]]
    rigid = [read_json(path) for path in inputs.get("rigid", [])]
    table = s2.compare_with_paper(pd.read_csv(inputs["table"]), fits, rcp, probes, _s2_reference(params), rigid)
    with atomic_path(outputs["table"]) as tmp:
        table.to_csv(tmp, index=False, float_format="%.6g")


@rule
def s2_fig02_velocity(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 004 fig. 2: velocity profiles at the smallest and largest I."""
    from .figures import s2

    s2.fig02_velocity(inputs["fields"], inputs["table"], outputs["figure"])


@rule
def s2_fig03_delta(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 004 fig. 3 and table 1: Δ and θ₁ against I."""
    from .figures import s2

    s2.fig03_delta(inputs["table"], inputs["angles"], outputs["figure"])


@rule
def s2_fig04_mu_I(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 004 fig. 4: μ and sin φ* against I with eq. 10 fits."""
    from .figures import s2

    s2.fig04_mu_I(inputs["table"], inputs["fits"], outputs["figure"])


@rule
def s2_fig05_nu_I(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 004 fig. 5: ν against I with the eq. 11 fit and the measured RCP."""
    from .figures import s2

    s2.fig05_nu_I(inputs["table"], inputs["fits"], inputs["rcp"], outputs["figure"])


@rule
def s2_fig06_network(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 004 fig. 6: contact networks at the smallest and largest I."""
    from .figures import s2

    s2.fig06_network(inputs["runs"], outputs["figure"])


@rule
def s2_fig07_connectivity(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 004 fig. 7: P_c, z, z* against I."""
    from .figures import s2

    s2.fig07_connectivity(inputs["table"], outputs["figure"])


@rule
def s2_fig09_polar(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 004 fig. 9: polar P(θ), f_n(θ) with eq. 12 fits."""
    from .figures import s2

    s2.fig09_polar(inputs["runs"], params["scene"]["coarse_grain"]["steady_from"], outputs["figure"])


@rule
def s2_fig10_mu_anisotropy(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 004 fig. 10: μ against its eq. 15 estimate from the anisotropies."""
    from .figures import s2

    s2.fig10_mu_anisotropy(inputs["table"], outputs["figure"])


@rule
def s2_fig11_anisotropy(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 004 fig. 11: a_c, a_n, θ_c, θ_n against I."""
    from .figures import s2

    s2.fig11_anisotropy(inputs["table"], outputs["figure"])


@rule
def s2_cost_accuracy(inputs, outputs, params, wildcards, log=None, threads=1):
    """S2 cost of each I point and error of μ₀, ν₀ against total CPU time."""
    from .figures import s2

    s2.cost_accuracy(inputs["table"], inputs["perf"], outputs["figure"])


@rule
def s2_stability(inputs, outputs, params, wildcards, log=None, threads=1):
    """S2 stability probes: results against κ, dt/t_c, e; refusals marked."""
    from .figures import s2

    s2.stability(inputs["probes"], _s2_reference(params), outputs["figure"])


@rule
def plane_shear_cost(inputs, outputs, params, wildcards, log=None, threads=1):
    """One speed-vs-accuracy run of S1 (``plane_shear.cost.variants[wildcards['variant']]``): its own
    packing and shear run at ``cost.velocity``, summarised by steady μ_e, a_c and the stage times;
    CPU seconds of the shear run (and of the packing) go to the perf record."""
    from .scenes import plane_shear as ps

    logger = get_logger("plane_shear_cost", log)
    name = wildcards["variant"]
    cfg = ps.variant_config(params["scene"], params["scene"]["cost"]["variants"][name])
    scene = ps.PlaneShear.from_config(cfg)
    paper_velocity = params["scene"]["cost"]["velocity"]
    seed = _seed(params["seed"], "plane_shear", "cost", name)
    cpu = time.process_time()
    sim, stats = ps.make_packing(scene, np.random.default_rng(seed), cfg["packing_time"])
    cpu_packing = time.process_time() - cpu
    packing = sim.snapshot()
    logger.info("variant %s: packing %s (%.1f CPU s)", name, stats, cpu_packing)
    sim, series, snapshots, wall, cpu_run = _plane_shear_shear(scene, cfg, packing, paper_velocity, logger)
    series = {k: np.asarray(v) for k, v in series.items()}
    transient, _, _, _, stages = _plane_shear_transient(scene, snapshots, series, scene.plate_velocity(paper_velocity),
                                                        cfg["coarse_grain"])
    t_from = cfg["coarse_grain"]["steady_from"] * transient["t"][-1]
    summary = ps.cost_summary(transient, stages, t_from, cfg["height"])
    logger.info("variant %s: %s", name, summary)
    write_json(outputs["summary"], {"provenance": provenance(params, seed=seed, dt=sim.dt, t_c=sim.t_c, steps=sim.step),
                                    "variant": name, "kappa": scene.kappa, "n_c": scene.n_c, "n_grains": stats["n_grains"],
                                    "particle_steps": sim.step * packing.n, **summary})
    _perf(outputs["perf"], f"plane_shear_cost {name}", wall, sim.step, packing.n, threads, cpu=cpu_run)


@rule
def s1_vs_paper(inputs, outputs, params, wildcards, log=None, threads=1):
    """``results/tables/s1_vs_paper.csv``: every number of REFERENCE §S1 beside the measured one."""
    import pandas as pd

    from .scenes import plane_shear as ps

    cfg = params["scene"]
    with open_h5(inputs["transient"]) as h5:
        series = {k: v[()] for k, v in h5["series"].items()}
        stages = read_provenance(h5)["stats"]
    fits = read_json(inputs["fits"])["fits"]
    t_from = cfg["coarse_grain"]["steady_from"] * series["t"][-1]
    rows = ps.compare_with_paper(series, stages, pd.read_csv(inputs["table"]), fits, cfg["height"], t_from)
    with atomic_path(outputs["table"]) as tmp:
        pd.DataFrame(rows).to_csv(tmp, index=False, float_format="%.6g")


@rule
def s1_cost_accuracy(inputs, outputs, params, wildcards, log=None, threads=1):
    """The S1 speed-vs-accuracy chart: cost variants and the default run against CPU seconds."""
    from .figures import s1

    s1.cost_accuracy(inputs["summaries"], inputs["perfs"], inputs["transient"], inputs["perf"], params["scene"],
                     outputs["figure"])


@rule
def s1_fig02_flow(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 002 fig. 2: horizontal flow state and T/A/S stages."""
    from .figures import s1

    s1.fig02_flow(inputs["transient"], outputs["figure"])


@rule
def s1_fig04_dilatancy(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 002 fig. 4: vertical velocity and dilatancy ε_yy."""
    from .figures import s1

    s1.fig04_dilatancy(inputs["transient"], outputs["figure"])


@rule
def s1_fig05_plate(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 002 fig. 5: top-plate stresses, μ′ and φ over the transient."""
    from .figures import s1

    s1.fig05_plate(inputs["transient"], outputs["figure"])


@rule
def s1_fig06_stress(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 002 fig. 6: bulk stresses and μ_e against μ′ over the transient."""
    from .figures import s1

    s1.fig06_stress(inputs["transient"], outputs["figure"])


@rule
def s1_fig07_network(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 002 fig. 7: force networks and contact statistics over the transient."""
    from .figures import s1

    s1.fig07_network(inputs["transient"], inputs["run"], outputs["figure"])


@rule
def s1_fig08_anisotropy(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 002 fig. 8: polar distributions and anisotropies over the transient."""
    from .figures import s1

    s1.fig08_anisotropy(inputs["transient"], outputs["figure"])


@rule
def s1_fig10_velocities(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 002 fig. 10: plate and bulk friction over the transient for every V_s."""
    from .figures import s1

    s1.fig10_velocities(inputs["transients"], outputs["figure"])


@rule
def s1_fig11_anisotropy(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 002 figs. 11 and 13b: anisotropies for every V_s and against I."""
    from .figures import s1

    s1.fig11_anisotropy_velocities(inputs["transients"], inputs["table"], outputs["figure"])


@rule
def s1_fig12_network(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 002 fig. 12: steady force networks and strong/weak statistics against V_s."""
    from .figures import s1

    s1.fig12_network_velocities(inputs["table"], inputs["runs"], outputs["figure"])


if __name__ == "__main__":  # pragma: no cover
    sys.exit("micromacro.pipeline is called by the Snakemake rules (rules/scripts/rule.py)")
