"""Scene S2b, inertial shear of frictionless regular pentagons between glued-grain walls (seed 004): its
declaration.

The cell, protocol, hooks, keys and runs are S2's (:mod:`micromacro.scenes.inertial_shear`): its scene class
reads ``grains.shape: pentagon`` (regular pentagons of circumscribed diameters in [D_min, 2 D_min], equal
area per class, random orientations, rotating; the engine's per-vertex law, :mod:`micromacro.dem.polygons`),
and its steady rows then add the contact classes, partial frictions and side–side clusters
(:func:`micromacro.scenes.inertial_shear.analysis.polygon_state`). Its own stages are S2's RCP, polar fits
and stability probes for its own section; its figures (:mod:`micromacro.figures.s2b`) draw the pentagons beside S2's disks
where S2 is enabled; its paper numbers are in :mod:`micromacro.papers.seed004`. docs/s2b.md.
"""
from ...analysis.fitting import Fit
from ..base import Scene, figure, table
from ..inertial_shear import KEYS, cell_stages, checker, probe_names, runs

NAME = "polygon_shear"
CATEGORY = "S2b inertial shear of frictionless pentagons (seed 004)"
_S2 = "micromacro.scenes.inertial_shear"


def declare(config):
    """S2b's own stages (its RCP, polar fits, κ, dt, e probes and the cost chart's refits), its figures and its tables; S2's steady table
    and fits are inputs of the side-by-side figures and rows when S2 is enabled."""
    from ...config import stage_params

    own = cell_stages(config, NAME)
    compare = {"scene": stage_params(config, NAME, "compare")}
    probes = {"probes": [f"results/runs/{NAME}/probes/{name}.json" for name in probe_names(config[NAME])]}
    steady = {"table": f"results/fits/{NAME}/steady.csv", "fits": f"results/fits/{NAME}/fits.json"}
    rcp = {"rcp": f"results/packings/{NAME}_rcp.json"}
    disks = ({"disks": "results/fits/inertial_shear/steady.csv", "disk_fits": "results/fits/inertial_shear/fits.json"}
             if config["inertial_shear"]["enabled"] else {})
    table_only = {"table": steady["table"]}
    own_runs = {"runs": [f"results/runs/{NAME}/{r.name}.h5" for r in runs(config[NAME])]}
    disk_runs = ({"disks": [f"results/runs/inertial_shear/{r.name}.h5" for r in runs(config["inertial_shear"])]}
                 if config["inertial_shear"]["enabled"] else {})

    def fig(name, draw, inputs):
        return figure(name, f"micromacro.figures.s2b:{draw}", inputs, CATEGORY)

    return [
        own["rcp"], own["polar"], own["probe"], own["extrapolation"],
        fig("s2b_fig03_delta", "fig03_delta", {**table_only, **disks}),
        fig("s2b_fig04_mu_I", "fig04_mu_I", {**steady, **disks}),
        fig("s2b_fig05_nu_I", "fig05_nu_I", {**steady, **rcp, **disks}),
        fig("s2b_fig06_contact_network", "fig06_contact_network", {**own_runs, **disk_runs}),
        fig("s2b_fig07_connectivity", "fig07_connectivity", table_only),
        fig("s2b_fig08_force_network", "fig08_force_network", own_runs),
        fig("s2b_fig09_polar", "fig09_polar", {"polar": f"results/fits/{NAME}/polar.json"}),
        fig("s2b_fig11_anisotropy", "fig11_anisotropy", {**table_only, **disks}),
        fig("s2b_fig12_side_side", "fig12_side_side", table_only),
        fig("s2b_fig13_partial_friction", "fig13_partial_friction", table_only),
        fig("s2b_fig14_clusters", "fig14_clusters", own_runs),
        fig("s2b_fig15_clusters", "fig15_clusters", table_only),
        fig("s2b_cost_accuracy", "cost_accuracy",
            {**table_only, "perf": [f"results/runs/{NAME}/{r.name}.perf.json" for r in runs(config[NAME])],
             "extrapolation": f"results/fits/{NAME}/extrapolation.json"}),
        figure("s2b_stability", "micromacro.figures.s2b:stability", probes, CATEGORY, compare),
        table("s2b_vs_paper", "micromacro.papers.seed004:s2b_vs_paper", {**steady, **rcp, **probes, **disks}, CATEGORY,
              compare),
        table("s2b_table1_angles", "micromacro.papers.seed004:s2b_table1_angles", table_only, CATEGORY),
    ]


SPEC = Scene(
    name=NAME, category=CATEGORY, scene=f"{_S2}.scene:InertialShear", keys=KEYS, runs=runs,
    hooks={"packing": f"{_S2}.stages:packing", "shear": f"{_S2}.stages:shear",
           "fields": "micromacro.analysis.bulk:gap_profile", "steady_row": f"{_S2}.stages:steady_row"},
    fits=(Fit("mu", "mu_power", 1), Fit("sin_phi_star", "mu_power", 1), Fit("nu", "nu_power", 1)),
    stages=declare, steady_order="I_nominal", check=checker(NAME),
)
