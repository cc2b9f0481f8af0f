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
import json
import sys
import time
import traceback

import numpy as np

from .io import runfile
from .io.atomic import atomic_h5, atomic_path, write_json
from .io.provenance import attach, provenance
from .progress import Progress, get_logger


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


def _perf(path, label, wall, steps, n_particles, threads):
    write_json(path, {
        "label": label, "wall_time_s": wall, "steps": steps, "particles": n_particles,
        "particle_steps_per_s": steps * n_particles / max(wall, 1e-12), "threads": threads,
    })


def _seed(master, *keys):
    """Seed for one stage: numpy SeedSequence of the master seed and stage keys (stable across runs)."""
    words = [master] + [int.from_bytes(k.encode(), "little") % (2**32) for k in keys]
    return int(np.random.SeedSequence(words).generate_state(1)[0])


# --------------------------------------------------------------------- S1: plane shear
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


@rule
def plane_shear_run(inputs, outputs, params, wildcards, log=None, threads=1):
    """One S1 shear run at the paper's velocity ``wildcards['velocity']``: series and snapshots."""
    from .scenes import plane_shear as ps

    logger = get_logger("plane_shear_run", log)
    cfg = params["scene"]
    scene = ps.PlaneShear.from_config(cfg)
    paper_velocity = float(wildcards["velocity"])
    (packing,) = runfile.read_snapshots(inputs["packing"])
    sim = ps.shear_simulation(scene, packing, paper_velocity)
    velocity = scene.plate_velocity(paper_velocity)
    total = int(np.ceil(cfg["duration"] / sim.dt))
    every, snap_every = cfg["series_every"], cfg["snapshot_every"]
    if snap_every % every:
        raise ValueError(f"plane_shear.snapshot_every ({snap_every}) must be a multiple of series_every ({every})")
    logger.info("run V_s = %g m/s (plate %.4g m/s, nominal I = %.4g): %d grains, dt = %.4g s = t_c/%g, %d steps",
                paper_velocity, velocity, scene.inertial_number(paper_velocity), packing.n, sim.dt,
                sim.t_c / sim.dt, total)
    progress = Progress(logger, f"plane_shear v{wildcards['velocity']}", total, packing.n)
    series, snapshots = {}, []
    start = time.perf_counter()
    while sim.step < total:
        if sim.step % snap_every == 0:
            snapshots.append(sim.snapshot())
        sim.run(min(every, total - sim.step))
        for key, value in ps.series_sample(sim, scene, velocity).items():
            series.setdefault(key, []).append(value)
        progress.update(sim.step, sim.t)
    snapshots.append(sim.snapshot())
    progress.update(sim.step, sim.t, force=True)
    wall = time.perf_counter() - start
    with atomic_h5(outputs["run"]) as h5:
        attach(h5, provenance(params, paper_velocity=paper_velocity, plate_velocity=velocity,
                              inertial_number=scene.inertial_number(paper_velocity), dt=sim.dt, t_c=sim.t_c,
                              steps=sim.step, particle_steps=sim.step * packing.n))
        runfile.write_box(h5, packing.box_lo, packing.box_hi, packing.periodic)
        runfile.write_particles(h5, packing)
        runfile.write_series(h5, series)
        for k, snap in enumerate(snapshots):
            runfile.write_snapshot(h5, k, snap)
    _perf(outputs["perf"], f"plane_shear_run v{paper_velocity:g}", wall, sim.step, packing.n, threads)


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
    import h5py
    import pandas as pd

    from . import cg
    from .fits import fit
    from .scenes import plane_shear as ps

    logger = get_logger("plane_shear_rheology", log)
    cfg = params["scene"]
    scene_d, opts = cfg["grains"]["diameter"], cfg["coarse_grain"]
    rows = []
    for fields_path, run_path in zip(inputs["fields"], inputs["runs"]):
        with h5py.File(run_path, "r") as h5:
            meta = json.loads(h5.attrs["provenance"])
        scene = ps.PlaneShear.from_config(meta["params"]["scene"])
        with h5py.File(fields_path, "r") as h5:
            fields = cg.fields_from_h5(h5["profile"])
            t_from = json.loads(h5.attrs["provenance"])["stats"]["t_from"]
        snapshots = runfile.read_snapshots(run_path, t_min=t_from)
        bulk = ps.bulk_mask(fields.grid["y"], snapshots, 3 * opts["width"] * scene_d + scene_d)
        row = {"V_s": meta["stats"]["paper_velocity"]}
        row.update(ps.steady_rheology(fields, bulk, snapshots, runfile.read_series(run_path), t_from, scene))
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


@rule
def s1_fig13_mu_I(inputs, outputs, params, wildcards, log=None, threads=1):
    """Seed 002 fig. 13: steady μ′, μ_e, μ* against I with their μ(I) fits."""
    from .figures import s1

    s1.fig13_mu_I(inputs["table"], inputs["fits"], outputs["figure"])


if __name__ == "__main__":  # pragma: no cover
    sys.exit("micromacro.pipeline is called by the Snakemake rules (rules/scripts/rule.py)")
