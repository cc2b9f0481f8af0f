"""Scene S2, inertial shear of frictionless disks between glued-grain walls (seed 004): its declaration.

Physics in :mod:`.scene` (units, RCP and packing protocols, the shear run, its samples), analyses in
:mod:`.analysis`, the stage functions in :mod:`.stages`, the paper's numbers in
:mod:`micromacro.papers.seed004`, figures in :mod:`micromacro.figures.s2`. Scene S2b (pentagons,
:mod:`micromacro.scenes.polygon_shear`) declares itself from the same pieces: :data:`KEYS`, :func:`runs`,
:func:`checker`, :func:`cell_stages` and the hooks, with ``grains.shape: pentagon`` in its section.
"""
from ...analysis.fitting import Fit
from ..base import Run, Scene, Stage, figure, table

NAME = "inertial_shear"
CATEGORY = "S2 inertial shear of frictionless disks (seed 004)"
_HERE = "micromacro.scenes.inertial_shear"
_BASE = ("grains", "contact", "integration", "pressure")
_CELL = ("width", "height", "wall_thickness")
_RUN = ("min_time", "samples", "snapshots")  # the strain is per run (runs)
KEYS = {
    "rcp": _BASE + ("compression", "rcp"),
    "packing": _BASE + _CELL + ("compression",),
    "run": _BASE + _CELL + _RUN,
    "probe": _BASE + _CELL + _RUN + ("probe", "coarse_grain"),
    "rigid": _BASE + _CELL + _RUN + ("coarse_grain",),
    "fields": ("grains", "coarse_grain"),
    "steady": ("grains", "pressure", "coarse_grain"),
    "polar": ("coarse_grain",),
    "compare": ("contact", "integration"),
}


def runs(section):
    """The sweep (one run per nominal I, named ``I<I>``, each from the packing), then the continued runs
    below it, each from the last snapshot of the run at the next higher I."""
    out = [Run(f"I{i:g}", params={"inertial": i, "strain": section["strain"]}) for i in section["inertial_numbers"]]
    above = f"I{min(section['inertial_numbers']):g}"
    for i in section["continued"]["inertial_numbers"]:
        out.append(Run(f"I{i:g}", start=above, params={"inertial": i, "strain": section["continued"]["strain"]}))
        above = f"I{i:g}"
    return out


def reference(cfg):
    """The study's κ, n_c and e (the ``contact`` and ``integration`` keys): the probe the others are compared with."""
    return {"kappa": cfg["contact"]["kappa"], "n_c": cfg["integration"]["n_c"],
            "restitution": cfg["contact"]["restitution"]}


def probe_names(section):
    """The stability probes ``k<κ>_n<n_c>_e<e>``: one of κ, n_c, e varied at a time from the study's."""
    ref = reference(section)
    probe = section["probe"]
    settings = ([(k, ref["n_c"], ref["restitution"]) for k in probe["kappas"]]
                + [(ref["kappa"], n, ref["restitution"]) for n in probe["n_cs"]]
                + [(ref["kappa"], ref["n_c"], e) for e in probe["restitutions"] + [ref["restitution"]]])
    return sorted({f"k{k:g}_n{n:g}_e{e:g}" for k, n, e in settings})


def checker(name):
    """The ``check`` of a seed-004 cell whose section is ``name`` (S2's, S2b's): the continued runs must chain
    downwards from the sweep's lowest I; their κ repeats need one."""
    def check(section):
        from ...config import ConfigError

        chain = [min(section["inertial_numbers"])] + list(section["continued"]["inertial_numbers"])
        if any(b >= a for a, b in zip(chain, chain[1:])):
            raise ConfigError(f"{name}.continued.inertial_numbers: each must be below the one before it "
                              f"and the first below the sweep's lowest I = {chain[0]:g}, got {chain[1:]}")
        if section["continued"]["kappas"] and len(chain) == 1:
            raise ConfigError(f"{name}.continued.kappas: the rigid-limit check repeats the lowest continued run; "
                              f"list at least one in {name}.continued.inertial_numbers")

    return check


check = checker(NAME)


def cell_stages(config, name):
    """The own stages of a seed-004 cell whose section is ``name`` (S2's, S2b's), by kind: ``rcp`` (random close
    packing), ``probe`` (stability probes), ``rigid`` (rigid-limit repeats), ``polar`` (fig. 9's fits) and
    ``extrapolation`` (the cost chart's refits); outputs under ``results/<stage>/<name>...``."""
    from ...config import stage_params

    section = config[name]
    keys = {stage: stage_params(config, name, stage) for stage in ("rcp", "probe", "rigid", "polar")}
    threads = section["threads"]
    all_runs = runs(section)
    run_path = f"results/runs/{name}/{{}}.h5".format
    lowest = all_runs[-1]  # the last continued run (or the sweep's last)
    by_nominal = sorted(all_runs, key=lambda r: r.params["inertial"])
    return {
        "rcp": Stage(f"{name}_rcp", f"{_HERE}.stages:rcp", {"rcp": f"results/packings/{name}_rcp.json",
                                                            "perf": f"results/packings/{name}_rcp.perf.json"},
                     params={"scene": keys["rcp"], "seed": config["seed"]}, threads=threads, runtime=60),
        "probe": Stage(f"{name}_probe", f"{_HERE}.stages:probe",
                       {"probe": f"results/runs/{name}/probes/k{{kappa}}_n{{nc}}_e{{e}}.json",
                        "perf": f"results/runs/{name}/probes/k{{kappa}}_n{{nc}}_e{{e}}.perf.json"},
                       {"packing": f"results/packings/{name}.h5"}, {"scene": keys["probe"]}, threads=threads,
                       runtime=120),
        "rigid": Stage(f"{name}_rigid", f"{_HERE}.stages:rigid",
                       {"probe": f"results/runs/{name}/rigid/k{{kappa}}.json",
                        "perf": f"results/runs/{name}/rigid/k{{kappa}}.perf.json"},
                       {"start": run_path(lowest.start) if lowest.start else f"results/packings/{name}.h5",
                        "reference": run_path(lowest.name)},
                       {"scene": keys["rigid"], "inertial": lowest.params["inertial"], "strain": lowest.params["strain"]},
                       threads=threads, mem_mb=4000, runtime=240),
        "polar": Stage(f"{name}_polar", f"{_HERE}.stages:polar", {"polar": f"results/fits/{name}/polar.json"},
                       {"runs": [run_path(r.name) for r in (by_nominal[0], by_nominal[-1])]},
                       {"scene": keys["polar"],
                        "inertial_numbers": [r.params["inertial"] for r in (by_nominal[0], by_nominal[-1])]}),
        "extrapolation": Stage(f"{name}_extrapolation", f"{_HERE}.stages:extrapolation",
                               {"extrapolation": f"results/fits/{name}/extrapolation.json"},
                               {"table": f"results/fits/{name}/steady.csv"}),
    }


def declare(config):
    """S2's own stages (RCP, probes, rigid-limit repeats, the polar fits, the extrapolation), its figures and
    its tables."""
    from ...config import stage_params

    section = config[NAME]
    keys = {"compare": stage_params(config, NAME, "compare")}
    all_runs = runs(section)
    run_path = "results/runs/inertial_shear/{}.h5".format
    steady = {"table": "results/fits/inertial_shear/steady.csv", "fits": "results/fits/inertial_shear/fits.json"}
    table_only = {"table": steady["table"]}
    probes = [f"results/runs/inertial_shear/probes/{name}.json" for name in probe_names(section)]
    rigid = [f"results/runs/inertial_shear/rigid/k{k:g}.json" for k in section["continued"]["kappas"]]

    def fig(name, draw, inputs, params=None):
        return figure(name, f"micromacro.figures.s2:{draw}", inputs, CATEGORY, params)

    return [
        *cell_stages(config, NAME).values(),
        fig("s2_fig02_velocity", "fig02_velocity",
            {"fields": [f"results/fields/inertial_shear/{r.name}.h5" for r in all_runs], **table_only}),
        fig("s2_fig03_delta", "fig03_delta", {**table_only, "angles": "results/tables/s2_table1_angles.csv"}),
        fig("s2_fig04_mu_I", "fig04_mu_I", steady),
        fig("s2_fig05_nu_I", "fig05_nu_I", {**steady, "rcp": "results/packings/inertial_shear_rcp.json"}),
        fig("s2_fig06_network", "fig06_network", {"runs": [run_path(r.name) for r in all_runs]}),
        fig("s2_fig07_connectivity", "fig07_connectivity", table_only),
        fig("s2_fig09_polar", "fig09_polar", {"polar": "results/fits/inertial_shear/polar.json"}),
        fig("s2_fig10_mu_anisotropy", "fig10_mu_anisotropy", table_only),
        fig("s2_fig11_anisotropy", "fig11_anisotropy", table_only),
        fig("s2_cost_accuracy", "cost_accuracy",
            {**table_only, "perf": [f"results/runs/inertial_shear/{r.name}.perf.json" for r in all_runs],
             "extrapolation": "results/fits/inertial_shear/extrapolation.json"}),
        fig("s2_stability", "stability", {"probes": probes}, {"scene": keys["compare"]}),
        table("s2_vs_paper", "micromacro.papers.seed004:s2_vs_paper",
              {**steady, "rcp": "results/packings/inertial_shear_rcp.json", "probes": probes, "rigid": rigid},
              CATEGORY, {"scene": keys["compare"]}),
        table("s2_table1_angles", "micromacro.papers.seed004:s2_table1_angles", table_only, CATEGORY),
    ]


SPEC = Scene(
    name=NAME, category=CATEGORY, scene=f"{_HERE}.scene:InertialShear", keys=KEYS, runs=runs,
    hooks={"packing": f"{_HERE}.stages:packing", "shear": f"{_HERE}.stages:shear",
           "fields": "micromacro.analysis.bulk:gap_profile", "steady_row": f"{_HERE}.stages:steady_row",
           "material": f"{_HERE}.scene:material"},
    fits=(Fit("mu", "mu_power", 1), Fit("sin_phi_star", "mu_power", 1), Fit("nu", "nu_power", 1),
          Fit("z_star", "nu_power", 4)),  # z* fitted as z*/4 (its isostatic value): eq. 11's nu0 is a fraction
    stages=declare, steady_order="I_nominal", check=check,
)
