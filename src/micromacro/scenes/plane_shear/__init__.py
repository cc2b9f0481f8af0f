"""Scene S1, 2D plane shear of frictional disks between rough plates (seed 002): its declaration.

Physics in :mod:`.scene` (units, packing protocol, the shear run, its samples), analyses in
:mod:`.analysis`, the stage functions in :mod:`.stages`, the paper's numbers in
:mod:`micromacro.papers.seed002`, figures in :mod:`micromacro.figures.s1`.
"""
from ...analysis.fitting import Fit
from ..base import Run, Scene, Stage, figure, table

NAME = "plane_shear"
CATEGORY = "S1 plane shear (seed 002)"
_HERE = "micromacro.scenes.plane_shear"
_CELL = ("grains", "contact", "integration", "width", "height", "solid_fraction", "pressure")
_RUN = ("servo_damping_ratio", "duration", "min_strain", "series_every", "snapshot_every")
KEYS = {
    "packing": _CELL + ("packing_time",),
    "run": _CELL + _RUN,
    "fields": ("grains", "coarse_grain"),
    "steady": ("grains", "pressure", "height", "coarse_grain"),
    "transient": ("coarse_grain",),
    "compare": ("height", "coarse_grain"),
    "cost": _CELL + _RUN + ("packing_time", "coarse_grain", "cost"),
}


def runs(section):
    """One run per paper velocity V_s, named ``v<V_s>``, each from the packing."""
    return [Run(f"v{v:g}", params={"velocity": v}) for v in section["velocities"]]


def declare(config):
    """S1's own stages (the transient of a run, the cost variants), its figures and its comparison table."""
    from ...config import stage_params

    section = config[NAME]
    keys = {stage: stage_params(config, NAME, stage) for stage in ("transient", "compare", "cost")}
    names = [run.name for run in runs(section)]
    steady = {"table": "results/fits/plane_shear/steady.csv", "fits": "results/fits/plane_shear/fits.json"}
    transient = f"results/fields/plane_shear/transient_v{section['transient_velocity']:g}.h5"
    transients = [f"results/fields/plane_shear/transient_{name}.h5" for name in names]
    variants = list(section["cost"]["variants"])
    cost = f"v{section['cost']['velocity']:g}"

    def fig(name, draw, inputs, params=None):
        return figure(name, f"micromacro.figures.s1:{draw}", inputs, CATEGORY, params)

    return [
        Stage("plane_shear_transient", f"{_HERE}.stages:transient",
              {"transient": "results/fields/plane_shear/transient_{run}.h5"}, {"run": "results/runs/plane_shear/{run}.h5"},
              {"scene": keys["transient"]}, runtime=30),
        Stage("plane_shear_cost", f"{_HERE}.stages:cost",
              {"summary": "results/cost/plane_shear/{variant}.json", "perf": "results/cost/plane_shear/{variant}.perf.json"},
              params={"scene": keys["cost"], "seed": config["seed"]}, threads=config["threads"], mem_mb=4000, runtime=60,),
        fig("s1_fig02_flow", "fig02_flow", {"transient": transient}),
        fig("s1_fig04_dilatancy", "fig04_dilatancy", {"transient": transient}),
        fig("s1_fig05_plate", "fig05_plate", {"transient": transient}),
        fig("s1_fig06_stress", "fig06_stress", {"transient": transient}),
        fig("s1_fig07_network", "fig07_network",
            {"transient": transient, "run": f"results/runs/plane_shear/v{section['transient_velocity']:g}.h5"}),
        fig("s1_fig08_anisotropy", "fig08_anisotropy", {"transient": transient}),
        fig("s1_fig10_velocities", "fig10_velocities", {"transients": transients}),
        fig("s1_fig11_anisotropy", "fig11_anisotropy_velocities", {"transients": transients, "table": steady["table"]}),
        fig("s1_fig12_network", "fig12_network_velocities",
            {"table": steady["table"], "runs": [f"results/runs/plane_shear/{name}.h5" for name in names]}),
        fig("s1_fig13_mu_I", "fig13_mu_I", steady),
        fig("s1_cost_accuracy", "cost_accuracy",
            {"summaries": [f"results/cost/plane_shear/{v}.json" for v in variants],
             "perfs": [f"results/cost/plane_shear/{v}.perf.json" for v in variants],
             "transient": f"results/fields/plane_shear/transient_{cost}.h5",
             "perf": f"results/runs/plane_shear/{cost}.perf.json"}, {"scene": keys["cost"]}),
        table("s1_vs_paper", "micromacro.papers.seed002:s1_vs_paper", {"transient": transient, **steady}, CATEGORY,
              {"scene": keys["compare"]}),
    ]


SPEC = Scene(
    name=NAME, category=CATEGORY, scene=f"{_HERE}.scene:PlaneShear", keys=KEYS, runs=runs,
    hooks={"packing": f"{_HERE}.stages:packing", "shear": f"{_HERE}.stages:shear",
           "fields": "micromacro.analysis.bulk:gap_profile", "steady_row": f"{_HERE}.stages:steady_row",
           "material": f"{_HERE}.scene:material"},
    fits=(Fit("mu_prime", "mu_I"), Fit("mu_e", "mu_I"), Fit("mu_star", "mu_I")),
    stages=declare,
)
