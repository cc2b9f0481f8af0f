"""The rheometer: homogeneous simple shear at fixed normal stress of other scenes' grains (seed 000's element
test), its declaration.

Physics in :mod:`.scene` (materials, the loose start, the Lees–Edwards run under a barostat), analyses in
:mod:`.analysis` (transient detection, steady values, when a run is precise enough) and :mod:`.fits`
(μ(I, p*) and φ(I, p*) per material), stage functions in :mod:`.stages`, the comparisons in
:mod:`micromacro.papers.seed000`, figures in :mod:`micromacro.figures.rheometer`.
"""
import numpy as np

from ..base import Run, Scene, Stage, figure, table

NAME = "rheometer"
CATEGORY = "Rheometer: mu(I, p*) of every material (seed 000)"
_HERE = "micromacro.scenes.rheometer"
_RUN = ("materials", "grains", "max_overlap", "servo", "precision", "samples_per_strain", "snapshots_per_strain",
        "blocks")
KEYS = {
    "packing": ("materials", "grains", "start_fraction"),
    "run": _RUN,
    "fields": ("materials", "coarse_grain"),
    "steady": ("materials", "blocks"),
    "fits": ("materials",),
}


def run_name(material, pstar, inertial):
    return f"{material}_p{pstar:g}_I{inertial:g}"


def grid_runs(section):
    """Every material's grid, chained: along each p* level the runs go down in I, each continuing the one
    before it; the first run of a level continues the first run of the level before it; the material's
    first run starts from its loose packing (named after the material)."""
    out = []
    for material, grid in section["materials"].items():
        left_out = {tuple(point) for point in grid["leave_out"]}
        level_head = None
        for pstar in grid["pressures"]:
            above = None
            for inertial in grid["inertial_numbers"]:
                if (pstar, inertial) in left_out:
                    continue
                name = run_name(material, pstar, inertial)
                start = above if above is not None else level_head
                out.append(Run(name, start=start, packing=None if start else material,
                               params={"material": material, "pstar": pstar, "inertial": inertial}))
                if above is None:
                    level_head = name
                above = name
    return out


def probe_runs(section, grid):
    """The probes (``probes.variants``): the grid point ``probes.{material, pstar, inertial}`` rerun with the
    barostat's gain or cadence changed (from the grid run's own start) or in a box of another size (from a
    loose start of that many grains, named ``<material>_N<grains>``)."""
    probes = section["probes"]
    base = next(r for r in grid if r.name == run_name(probes["material"], probes["pstar"], probes["inertial"]))
    out = []
    for variant, change in probes["variants"].items():
        params = dict(base.params, probe=variant, **change)
        if "grains" in change:
            out.append(Run(f"probe_{variant}", packing=f"{probes['material']}_N{change['grains']}", params=params))
        else:
            out.append(Run(f"probe_{variant}", start=base.start, packing=base.packing, params=params))
    return out


def runs(section):
    """The grid runs, then the probes."""
    grid = grid_runs(section)
    return grid + probe_runs(section, grid)


def material_section(config, name, grid):
    """The keys of a scene's config section that make material ``name`` (the rheometer's copy): the grains,
    contact law, integration and (2D: k_n = κ P) pressure of scene ``grid['scene']`` (default: ``name``), with
    the grid's ``contact`` values (a variant: the same grains with another μ) put over the scene's."""
    from ...config import ConfigError
    from .. import SCENES

    scene = grid.get("scene", name)
    if scene not in SCENES or "material" not in SCENES[scene].hooks:
        raise ConfigError(f"rheometer.materials.{name}: {scene} is not a scene whose grains the rheometer can shear "
                          "(name one with the scene key)")
    section = config[scene]
    out = {key: section[key] for key in ("grains", "contact", "integration", "pressure") if key in section}
    out["contact"] = {**out["contact"], **grid.get("contact", {})}
    out["scene"] = scene
    return out


def derive(config):
    """Copy each material's grains, contact law, integration and pressure from its scene's section."""
    for name, grid in config[NAME]["materials"].items():
        grid["properties"] = material_section(config, name, grid)


def check(section):
    """The probes' point must be on its material's grid."""
    from ...config import ConfigError

    probes = section["probes"]
    if not probes["variants"]:
        return
    grid = section["materials"].get(probes["material"])
    if grid is None:
        raise ConfigError(f"rheometer.probes.material: {probes['material']} is not one of rheometer.materials")
    names = {r.name for r in grid_runs(section)}
    if run_name(probes["material"], probes["pstar"], probes["inertial"]) not in names:
        raise ConfigError(f"rheometer.probes: (p* = {probes['pstar']:g}, I = {probes['inertial']:g}) is not a run "
                          f"of the {probes['material']} grid")


def cost_inputs(section):
    """The runs of the cost chart: along the window, the grid runs of the probes' material and p* nearest
    I = 0.01 and 0.1 (in log I); over box size, the probes with their own box and their grid point's run."""
    probes = section["probes"]
    level = [r for r in grid_runs(section) if r.params["material"] == probes["material"]
             and r.params["pstar"] == probes["pstar"]]
    along = sorted({min(level, key=lambda r: abs(np.log(r.params["inertial"] / i))).name for i in (0.01, 0.1)}
                   if level else [])
    sizes = [run_name(probes["material"], probes["pstar"], probes["inertial"])] if probes["variants"] else []
    sizes += [r.name for r in probe_runs(section, grid_runs(section)) if "grains" in r.params]

    def paths(names, suffix):
        return [f"results/runs/rheometer/{name}{suffix}" for name in names]

    return {"runs": paths(along, ".h5"), "sizes": paths(sizes, ".h5")}


def declare(config):
    """The rheometer's fits, its figures and tables."""
    from ...config import stage_params

    section = config[NAME]
    grid = {"scene": stage_params(config, NAME, "fits")}
    steady = {"table": "results/fits/rheometer/steady.csv"}
    fits = {"fits": "results/fits/rheometer/laws.json"}
    scenes = {name: f"results/fits/{name}/steady.csv" for name, grid in section["materials"].items()
              if grid.get("scene", name) == name and not grid.get("contact")}  # a scene's own grains
    perf = [f"results/runs/rheometer/{r.name}.perf.json" for r in runs(section)]
    cost = {"cost": "results/fits/rheometer/cost.json"}

    def fig(name, draw, inputs, params=None):
        return figure(name, f"micromacro.figures.rheometer:{draw}", inputs, CATEGORY, params)

    return [
        Stage("rheometer_fits", f"{_HERE}.stages:fits", fits, steady, grid),
        Stage("rheometer_cost", f"{_HERE}.stages:cost", cost, cost_inputs(section),
              {"scene": stage_params(config, NAME, "steady")}),
        fig("rheo_mu_I", "mu_I", {**steady, **fits}, grid),
        fig("rheo_phi_I", "phi_I", {**steady, **fits}),
        fig("rheo_fabric", "fabric", {**steady, **fits}),
        fig("rheo_consistency", "consistency", {**steady, **fits, "scenes": list(scenes.values())}, grid),
        fig("rheo_cost_accuracy", "cost_accuracy", {**steady, **cost, "perf": perf}),
        table("rheometer_consistency", "micromacro.papers.seed000:consistency",
              {**steady, **fits, "scenes": list(scenes.values())}, CATEGORY, grid),
        table("rheometer_vs_paper", "micromacro.papers.seed000:rheometer_vs_paper", {**steady, **fits}, CATEGORY, grid),
    ]


SPEC = Scene(
    name=NAME, category=CATEGORY, scene=f"{_HERE}.scene:Rheometer", keys=KEYS, runs=runs,
    hooks={"packing": f"{_HERE}.stages:packing", "shear": f"{_HERE}.stages:shear",
           "fields": f"{_HERE}.stages:fields", "steady_row": f"{_HERE}.stages:steady_row"},
    fits=(), stages=declare, check=check, derive=derive,
)
