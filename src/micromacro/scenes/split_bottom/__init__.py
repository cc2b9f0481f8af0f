"""Scene S3: the 3D split-bottom ring shear cell (seed 001; seeds 000 and 003 use the same cell), its declaration.

Physics in :mod:`.scene` (the cell, its grains and walls, the packing protocol, the shear run), analyses in
:mod:`.analysis` (the band, the stress in it, the anisotropy along the shear path, the balances), stage
functions in :mod:`.stages`, the comparison in :mod:`micromacro.papers.seed001`, figures in
:mod:`micromacro.figures.s3` (docs/split_bottom.md).
"""
from ..base import Run, Scene, Stage, figure, table

NAME = "split_bottom"
CATEGORY = "S3 split-bottom ring shear cell (seed 001)"
_HERE = "micromacro.scenes.split_bottom"
_CELL = ("cell", "grains", "contact", "gravity", "walls", "integration", "packing")
KEYS = {
    "packing": _CELL,
    "run": _CELL + ("frequency", "shear"),
    "fields": ("grains", "coarse_grain"),
    "steady": ("coarse_grain", "analysis"),
    "kernels": ("coarse_grain", "analysis"),
}
MAIN = "main"


def runs(section):
    """The main run at the configured frequency in the configured wedge, then the probes (``probes``): the
    same turns at another frequency, or in a wedge ``wedge_factor`` times as wide (from its own packing)."""
    from .stages import wedge_packing

    out = [Run(MAIN, params={"name": MAIN})]
    for name, change in section["probes"].items():
        factor = change.get("wedge_factor", 1)
        out.append(Run(name, packing=wedge_packing(factor) if factor != 1 else None, params={"name": name, **change}))
    return out


def derive(config):
    """The steady window is the last ``coarse_grain.window_turns`` turns of each run (seed 001 averages over
    25.4 s at f = 0.01/s, 0.254 turns): ``coarse_grain.steady_from`` = 1 − window_turns/shear.turns."""
    section = config[NAME]
    section["coarse_grain"]["steady_from"] = 1.0 - section["coarse_grain"]["window_turns"] / section["shear"]["turns"]


def check(section):
    """The window must fit in the run, and hold at least two snapshots per block."""
    from ...config import ConfigError

    cg, shear = section["coarse_grain"], section["shear"]
    if cg["window_turns"] >= shear["turns"]:
        raise ConfigError(f"split_bottom.coarse_grain.window_turns ({cg['window_turns']:g}) must be below "
                          f"split_bottom.shear.turns ({shear['turns']:g})")
    if cg["window_turns"] * shear["snapshots_per_turn"] < 2 * cg["blocks"]:
        raise ConfigError("split_bottom: the window holds fewer than two snapshots per block "
                          "(raise shear.snapshots_per_turn or coarse_grain.window_turns)")


def declare(config):
    """Its own stages (the band per height and through time; the kernel-width study), figures and tables."""
    from ...config import stage_params

    section = config[NAME]
    names = [r.name for r in runs(section)]
    run_paths = [f"results/runs/{NAME}/{n}.h5" for n in names]
    field_paths = [f"results/fields/{NAME}/{n}.h5" for n in names]
    steady = {"table": f"results/fits/{NAME}/steady.csv"}
    band = {"band": f"results/fits/{NAME}/band.json"}
    kernels = {"kernels": f"results/fits/{NAME}/kernels.json"}
    main = {"fields": f"results/fields/{NAME}/{MAIN}.h5"}
    perf = {"perf": [f"results/runs/{NAME}/{n}.perf.json" for n in names]}

    def fig(name, draw, inputs):
        return figure(name, f"micromacro.figures.s3:{draw}", inputs, CATEGORY)

    return [
        Stage(f"{NAME}_band", f"{_HERE}.stages:band", band, {"runs": run_paths, "fields": field_paths},
              {"scene": stage_params(config, NAME, "steady")}),
        Stage(f"{NAME}_kernels", f"{_HERE}.stages:kernels", kernels, {"run": run_paths[0]},
              {"scene": stage_params(config, NAME, "kernels")}),
        fig("s3_fig2_strain_rate", "strain_rate_map", {**main, **band}),
        fig("s3_fields", "field_maps", {**main, **band}),
        fig("s3_fig3_stress", "stress_against_pressure", {**main, **band, **steady}),
        fig("s3_fig5_shear_path", "anisotropy_against_shear_path", {**main, **band, **steady}),
        fig("s3_band", "band_by_height", {**band, **kernels, **steady}),
        fig("s3_kernel_width", "kernel_width", kernels),
        fig("s3_cost_accuracy", "cost_accuracy", {**band, **steady, **perf}),
        table("s3_vs_paper", "micromacro.papers.seed001:s3_vs_paper", steady, CATEGORY),
        table("s3_checks", "micromacro.papers.seed001:s3_checks", steady, CATEGORY),
    ]


SPEC = Scene(
    name=NAME, category=CATEGORY, scene=f"{_HERE}.scene:SplitBottom", keys=KEYS, runs=runs,
    hooks={"packing": f"{_HERE}.stages:packing", "shear": f"{_HERE}.stages:shear",
           "fields": f"{_HERE}.stages:fields", "steady_row": f"{_HERE}.stages:steady_row",
           "material": f"{_HERE}.scene:material"},
    fits=(), stages=declare, check=check, derive=derive,
)
