"""Scene S3, its stages: the hooks of the generic packing, run, fields and steady stages, and its own stages
(the band per height and through time, the kernel-width study), with the pipeline's signature
``(inputs, outputs, params, wildcards, log, threads)``."""
import dataclasses

import numpy as np

from ...io.atomic import write_json
from ...io.provenance import config_hash, provenance
from ...progress import Progress, get_logger
from . import analysis as an
from . import scene as sc


def scene_of(cfg, run=None):
    """The cell of a stage's config, with a run's (or a named packing's) changes: ``frequency`` (1/s) and
    ``wedge_factor`` (the wedge that many times the configured one)."""
    run = run or {}
    scene = sc.SplitBottom.from_config(cfg, **({"frequency": run["frequency"]} if "frequency" in run else {}))
    factor = run.get("wedge_factor", 1)
    return scene if factor == 1 else dataclasses.replace(scene, wedge_angle=factor * scene.wedge_angle)


def scene_of_run(meta):
    """The cell a run was made in, from its provenance record (its scene keys and its own changes)."""
    return scene_of(meta["params"]["scene"], meta["params"]["run"])


def wedge_packing(factor):
    """Name of the packing of a wedge ``factor`` times the configured one (:func:`packing`)."""
    return f"wedge_x{factor:g}"


def packing(cfg, rng, logger, name=None):
    """The poured and settled cell (:func:`.scene.make_packing`); the named packing ``wedge_x<k>`` is the
    same protocol in a wedge k times as wide."""
    factor = float(name.removeprefix("wedge_x")) if name else 1
    scene = scene_of(cfg, {"wedge_factor": factor})
    logger.info("split-bottom cell: R_i = %g m, wedge %.3g deg, H = %g m; pouring", scene.inner_radius,
                np.degrees(scene.wedge_angle), scene.height)
    last = [0.0]

    def progress(sim, ke):
        if sim.t - last[0] >= 0.1:
            last[0] = sim.t
            logger.info("settling: t = %.3g s, step %d, E_kin/(N m g d) = %.3g", sim.t, sim.step, ke)

    snap, stats = sc.make_packing(scene, rng, cfg["packing"], progress)
    stats["wedge_angle"] = scene.wedge_angle
    return snap, stats


def shear(cfg, run, start, logger, checkpoint):
    """One shear run: ``shear.turns`` turns of the outer parts at the run's frequency from the settled
    packing, series and snapshots at fixed numbers per turn, so that runs at different rates are sampled
    alike (the band is rate-independent in the slow regime: turning, not time, measures a run).
    Returns (simulation, series, snapshots, wall s, CPU s, statistics)."""
    scene = scene_of(cfg, run)
    opts = cfg["shear"]
    per_turn = 1.0 / scene.frequency
    height, phi = sc.filling_height(start, scene)
    label = f"split_bottom f={scene.frequency:g}/s wedge={np.degrees(scene.wedge_angle):.3g} deg"
    logger.info("%s: %d grains, %g turns (%.4g s), H = %.4g m", label, start.n, opts["turns"],
                opts["turns"] * per_turn, height)
    out = sc.shear(scene, start, opts["turns"] * per_turn, per_turn / opts["series_per_turn"],
                   per_turn / opts["snapshots_per_turn"], max_overlap=opts["max_overlap"],
                   progress=lambda total, n: Progress(logger, label, total, n), checkpoint=checkpoint,
                   key=config_hash([cfg, run]))
    sim = out.sim
    free = start.group < 0
    stats = dict(frequency=scene.frequency, wedge_angle=scene.wedge_angle, dt=sim.dt, t_c=sim.t_c,
                 steps=sim.step, particle_steps=sim.step * sim.n, n_grains=int(free.sum()), turns=opts["turns"],
                 duration=sim.t, filling_height=height, solid_fraction=phi,
                 weight=float(np.sum(start.mass[free]) * scene.gravity),
                 max_overlap=float(np.max(out.series["max_overlap"])))
    return sim, out.series, out.snapshots, out.wall, out.cpu, stats


def grid(cfg, scene, top):
    """The (r, z) grid of the fields (m): the paper's cells Δr × Δz (``coarse_grain.dr``, ``dz``) across the
    ring, and in z over the kernel's whole support, from −3w to ``top`` + 3w, so that z-integrals of the
    fields (the torque through a cylinder) hold every contact."""
    opts = cfg["coarse_grain"]
    w = opts["width"] * scene.d
    r = np.arange(scene.inner_radius + 0.5 * opts["dr"], scene.outer_radius, opts["dr"])
    z = opts["dz"] * (np.arange(np.floor(-3 * w / opts["dz"]), np.ceil((top + 3 * w) / opts["dz"])) + 0.5)
    return r, z


def coarse_grain(snapshots, cfg, scene, width, logger):
    """Time-averaged axisymmetric fields of ``snapshots`` (kernel ``coarse_grain.kernel`` of width ``width``
    in d) on :func:`grid`, with ``coarse_grain.blocks`` block averages kept for the errors of derived
    quantities."""
    from ... import cg

    opts = cfg["coarse_grain"]
    top = max(float(np.max(s.x[s.group < 0, 2] + s.radius[s.group < 0])) for s in snapshots)
    r, z = grid(cfg, scene, top)
    logger.info("%d snapshots in t = [%.4g, %.4g] s on %d x %d (r, z) points, %s kernel w = %g d",
                len(snapshots), snapshots[0].t, snapshots[-1].t, r.size, z.size, opts["kernel"], width)
    per_snapshot = [cg.axisymmetric(s, r, z, kernel=opts["kernel"], width=width * scene.d,
                                    wedge=scene.wedge_angle) for s in snapshots]
    return cg.time_average(per_snapshot, n_blocks=min(opts["blocks"], len(snapshots)), keep_blocks=True)


def fields(snapshots, cfg, logger, meta):
    """The run's steady-window fields (:func:`coarse_grain` at the configured kernel width), in its wedge."""
    return coarse_grain(snapshots, cfg, scene_of_run(meta), cfg["coarse_grain"]["width"], logger)


def _window_series(series, t_from):
    keep = np.asarray(series["t"]) >= t_from
    return {k: np.asarray(v)[keep] for k, v in series.items()}


def band_summary(scene, fields, snapshots, height, cfg):
    """What the steady window says of the band: per height (:func:`.analysis.band_by_height`), at the surface
    (:func:`.analysis.surface_profile` of the window's blocks: R_c and W with the blocks' standard error, the
    band wanders collectively) and its change across the window (:func:`.analysis.drift`)."""
    opts = cfg["analysis"]
    depth, dr, blocks = opts["surface_depth"] * scene.d, opts["surface_dr"], cfg["coarse_grain"]["blocks"]
    rows = an.band_by_height(fields, scene, top=height)
    record = an.band_record(snapshots, scene, height, depth, dr, blocks)
    whole, report = an.band_fit(an.surface_profile(snapshots, scene, height, depth, dr))
    out = {"heights": rows, "record": record, "Rc": whole["Rc"], "W": whole["W"], "reliable": report.reliable}
    for key in ("Rc", "W"):
        values = np.array([b[key] for b in record])
        out[f"{key}_err"] = float(values.std(ddof=1) / np.sqrt(len(values)))
        out[f"{key}_drift"], out[f"{key}_drift_err"] = an.drift([b["t"] for b in record], values,
                                                                [b[f"{key}_err"] for b in record])
    return out


def stress_summary(scene, fields, rows, window, cfg):
    """μ_macro and σ_D/|τ| in the band with their block errors (:func:`.analysis.macroscopic_friction`), the
    inertial number, shape factor and tilt there, and the anisotropy against the shear path
    (:func:`.analysis.anisotropy_fits`) over every cell with p ≥ ``analysis.min_pressure``: (scalars, the
    fits' reports by name, the envelope (l, s_D, error))."""
    from ...cg import block_error

    opts = cfg["analysis"]
    cells = an.cell_analysis(fields, scene)
    mask = an.band_cells(fields, rows, cells["p"], opts["min_pressure"])
    (mu, ratio), (mu_err, ratio_err) = block_error(fields, lambda f: an.macroscopic_friction(f, mask, scene))
    loaded = cells["p"] >= opts["min_pressure"]
    l, s = an.shear_path(fields, window)[loaded], cells["s_D"][loaded]
    reports, envelope = an.anisotropy_fits(l, s, mu, opts["anisotropy"])
    scalars = {"mu_macro": float(mu), "mu_macro_err": float(mu_err), "sigmaD_over_tau": float(ratio),
               "sigmaD_over_tau_err": float(ratio_err), "band_cells": int(mask.sum()),
               "I_band_median": float(np.median(cells["inertial"][mask])) if mask.any() else np.nan,
               "pstar_band_median": float(np.median(cells["p"][mask]) * scene.d / scene.kn) if mask.any() else np.nan,
               "I_band_max": float(np.max(cells["inertial"][mask])) if mask.any() else np.nan,
               "lambda_sigma_band": float(np.median(cells["lambda_sigma"][mask])) if mask.any() else np.nan,
               "tilt_band_deg": float(np.degrees(np.median(cells["tilt"][mask]))) if mask.any() else np.nan,
               "fabric_deviator_band": float(np.median(cells["fabric_deviator"][mask])) if mask.any() else np.nan}
    return scalars, reports, envelope


def balance_summary(scene, snapshots, series, stats, cfg):
    """The window's balances: the torques of the grains on the still parts (the still bottom, the inner wall
    and cylinder) and on the moving ones and their sum (block errors of each series), the torque through the
    cylinder r = R_s of the coarse-grained stress (:func:`.analysis.slit_torque`, kernel
    ``analysis.torque_width``), the walls' load against the free grains' weight, and the still torque's
    change across the window."""
    from ...analysis.steady import block_mean

    torque, cyl = np.asarray(series["torque"]), np.asarray(series["cylinder_torque"])
    still = torque[:, sc.STILL_BOTTOM] + torque[:, sc.INNER_WALL] + cyl[:, 0]
    moving = torque[:, sc.MOVING_BOTTOM] + torque[:, sc.OUTER_WALL] + cyl[:, 1]
    load = (np.sum(series["load"], axis=1) + series["plane_load"] + np.sum(series["cylinder_load"], axis=1))
    blocks = cfg["coarse_grain"]["blocks"]
    out = {}
    for name, values in (("torque_still", still), ("torque_moving", moving), ("torque_sum", still + moving),
                         ("load", load / stats["weight"])):
        out[name], out[f"{name}_err"] = block_mean(values, blocks)
    out["torque_still_drift"], out["torque_still_drift_err"] = an.drift(series["t"], still,
                                                                        np.full(still.size, np.nan))
    out["torque_cg"], out["torque_cg_err"] = an.slit_torque(snapshots, scene, cfg["analysis"]["torque_width"],
                                                            blocks)
    return out


def steady_row(scene, meta, fields, snapshots, series, t_from, cfg):
    """The steady table's row of one run: the band at the surface, μ_macro, σ_D/|τ|, α, the balances (the
    scalars of :func:`band_summary`, :func:`stress_summary`, :func:`balance_summary`) and its cost."""
    scene = scene_of_run(meta)
    stats = meta["stats"]
    window = snapshots[-1].t - snapshots[0].t
    band = band_summary(scene, fields, snapshots, stats["filling_height"], cfg)
    stress, fits, _ = stress_summary(scene, fields, band["heights"], window, cfg)
    row = {"run": meta["params"]["run"]["name"], "frequency": scene.frequency,
           "wedge_deg": float(np.degrees(scene.wedge_angle)), "grains": stats["n_grains"],
           "filling_height": stats["filling_height"], "slit_radius": scene.slit_radius,
           "Rc_law": scene.surface_centre(stats["filling_height"]),
           "window": window, "window_turns": window * scene.frequency}
    row.update({k: v for k, v in band.items() if k not in ("heights", "record")})
    row.update(stress)
    for name, key in (("alpha", "envelope"), ("alpha_relaxation", "relaxation")):
        report = fits.get(key)
        row[name] = report.values["alpha"] if report else np.nan
        row[f"{name}_err"] = report.stderr["alpha"] if report else np.nan
        row[f"{name}_reliable"] = bool(report and report.reliable)
    row.update(balance_summary(scene, snapshots, _window_series(series, t_from), stats, cfg))
    row.update(particle_steps=stats["particle_steps"], max_overlap=stats["max_overlap"])
    return row


def _band_entry(run_path, fields_path, cfg):
    """One run's entry of ``band.json``: :func:`band_summary` (per height, through the window), the band
    through the whole run (:func:`.analysis.band_record` over blocks of ``coarse_grain.blocks`` snapshots'
    length), the sub-windows' μ_macro, R_c and W (the window's first k blocks, for the cost chart), and the
    anisotropy's envelope and fits (:func:`stress_summary`)."""
    from ... import cg
    from ...io import runfile
    from ...pipeline.common import read_fields, read_provenance

    meta = read_provenance(run_path)
    fields, t_from = read_fields(fields_path)
    scene = scene_of_run(meta)
    everything = runfile.read_snapshots(run_path)
    snapshots = [s for s in everything if s.t >= t_from]
    height, opts, blocks = meta["stats"]["filling_height"], cfg["analysis"], cfg["coarse_grain"]["blocks"]
    depth = opts["surface_depth"] * scene.d
    window = snapshots[-1].t - snapshots[0].t
    band = band_summary(scene, fields, snapshots, height, cfg)
    stress, fits, envelope = stress_summary(scene, fields, band["heights"], window, cfg)
    per_block = len(snapshots) / blocks
    through = an.band_record(everything, scene, height, depth, opts["surface_dr"],
                             max(2, int(round(len(everything) / per_block))))
    sub = []
    for k in range(1, blocks + 1):
        part = cg.time_average(fields.blocks[:k]) if k > 1 else fields.blocks[0]
        count = int(round(k * per_block))
        band_k, _ = an.band_fit(an.surface_profile(snapshots[:count], scene, height, depth, opts["surface_dr"]))
        mask = an.band_cells(part, band["heights"], an.cell_analysis(part, scene)["p"], opts["min_pressure"])
        mu, _ = an.macroscopic_friction(part, mask, scene)
        sub.append({"blocks": k, "t_end": snapshots[count - 1].t, "mu_macro": float(mu), **band_k})
    return {"run": meta["params"]["run"]["name"], "t_from": t_from, "duration": meta["stats"]["duration"],
            "frequency": scene.frequency, "wedge_angle": scene.wedge_angle, "filling_height": height,
            "d": scene.d, "density": scene.density, "min_pressure": opts["min_pressure"],
            "window": window, "heights": band["heights"], "window_record": band["record"], "record": through,
            "sub_windows": sub, "stress": stress, "fits": {name: r.to_dict() for name, r in fits.items()},
            "envelope": {"l": envelope[0].tolist(), "s_D": envelope[1].tolist(), "err": envelope[2].tolist()}}


def band(inputs, outputs, params, wildcards, log=None, threads=1):
    """``band.json``: :func:`_band_entry` of every run."""
    logger = get_logger("split_bottom_band", log)
    entries = []
    for run_path, fields_path in zip(inputs["runs"], inputs["fields"]):
        entries.append(_band_entry(run_path, fields_path, params["scene"]))
        logger.info("%s: R_c = %.5g m, W = %.4g m at the surface; mu_macro = %.4g", run_path,
                    entries[-1]["window_record"][-1]["Rc"], entries[-1]["window_record"][-1]["W"],
                    entries[-1]["stress"]["mu_macro"])
    write_json(outputs["band"], {"provenance": provenance(params), "runs": entries})


def kernels(inputs, outputs, params, wildcards, log=None, threads=1):
    """The kernel-width study of the main run: its window's fields at each width w of
    ``analysis.kernel_widths`` (every ``analysis.kernel_every``-th snapshot), the band per height at each, and
    per height the line W² = W₀² + c w² through them: W₀ the band width corrected for the kernel (a Gaussian
    of standard deviation w widens an erf profile of width W to sqrt(W² + 2w²): c = 2 expected)."""
    from ...pipeline.common import read_provenance, read_window

    logger = get_logger("split_bottom_kernels", log)
    cfg = params["scene"]
    meta = read_provenance(inputs["run"])
    scene = scene_of_run(meta)
    snapshots = read_window(inputs["run"], cfg)[1][:: cfg["analysis"]["kernel_every"]]
    widths = sorted(cfg["analysis"]["kernel_widths"])
    studies = []
    for w in widths:
        f = coarse_grain(snapshots, cfg, scene, w, logger)
        studies.append({"width": w, "heights": an.band_by_height(f, scene, top=meta["stats"]["filling_height"])})
    write_json(outputs["kernels"], {"provenance": provenance(params), "d": scene.d, "studies": studies,
                                    "corrected": an.kernel_correction(studies, scene.d)})
