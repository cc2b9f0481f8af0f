# Names shared by the rules: the runs of each scene and the study's targets.
from micromacro.config import s2_runs, stage_params

PS = config["plane_shear"]
PS_VELOCITIES = [f"{v:g}" for v in PS["velocities"]]

PS_TRANSIENT = f"{PS['transient_velocity']:g}"
S1_FIGURES = ["s1_fig02_flow", "s1_fig04_dilatancy", "s1_fig05_plate", "s1_fig06_stress", "s1_fig07_network",
              "s1_fig08_anisotropy", "s1_fig10_velocities", "s1_fig11_anisotropy", "s1_fig12_network",
              "s1_fig13_mu_I", "s1_cost_accuracy"]
PS_COST = list(PS["cost"]["variants"])
PS_COST_VELOCITY = f"{PS['cost']['velocity']:g}"
FIGURES = [f"results/figures/{name}.png" for name in S1_FIGURES] if PS["enabled"] else []
TABLES = ["results/tables/s1_vs_paper.csv"] if PS["enabled"] else []

IS = config["inertial_shear"]
IS_RUNS = s2_runs(IS)  # nominal I -> strain, and the run it continues (None: from the packing)
IS_INERTIAL = list(IS_RUNS)
IS_LOWEST = IS_INERTIAL[-1]  # the last continued run (or the sweep's last)
IS_RIGID = [f"{k:g}" for k in IS["continued"]["kappas"]]  # its rigid-limit repeats at stiffer kappa


def s2_start_of(name):
    """What S2 run ``name`` starts from: the packing, or the run it continues."""
    above = IS_RUNS[name]["start"]
    return "results/packings/inertial_shear.h5" if above is None else f"results/runs/inertial_shear/I{above}.h5"


IS_REF = {"kappa": IS["contact"]["kappa"], "nc": IS["integration"]["n_c"], "e": IS["contact"]["restitution"]}
IS_PROBES = sorted({f"k{k:g}_n{n:g}_e{e:g}" for k, n, e in
                    [(k, IS_REF["nc"], IS_REF["e"]) for k in IS["probe"]["kappas"]]
                    + [(IS_REF["kappa"], n, IS_REF["e"]) for n in IS["probe"]["n_cs"]]
                    + [(IS_REF["kappa"], IS_REF["nc"], e) for e in IS["probe"]["restitutions"] + [IS_REF["e"]]]})
S2_FIGURES = ["s2_fig02_velocity", "s2_fig03_delta", "s2_fig04_mu_I", "s2_fig05_nu_I", "s2_fig06_network",
              "s2_fig07_connectivity", "s2_fig09_polar", "s2_fig10_mu_anisotropy", "s2_fig11_anisotropy",
              "s2_cost_accuracy", "s2_stability"]
if IS["enabled"]:
    FIGURES += [f"results/figures/{name}.png" for name in S2_FIGURES]
    TABLES += ["results/tables/s2_vs_paper.csv", "results/tables/s2_table1_angles.csv"]

# S2 (seed 004): every figure reads the steady table, fits, runs or probes of the inertial-shear study.
S2_TABLE = "results/fits/inertial_shear/steady.csv"
S2_FITS = "results/fits/inertial_shear/fits.json"
S2_RUNS = expand("results/runs/inertial_shear/I{inertial}.h5", inertial=IS_INERTIAL)
S2_CATEGORY = "S2 inertial shear of frictionless disks (seed 004)"


def s2_figure(name):
    """The png (with its caption, for the report) and pdf outputs of S2 figure ``name``."""
    return dict(figure=report(f"results/figures/{name}.png", caption=f"captions/{name}.rst", category=S2_CATEGORY),
                pdf=f"results/figures/{name}.pdf")


wildcard_constraints:
    velocity=r"[0-9.]+",
    inertial=r"[0-9.e+-]+",
    kappa=r"[0-9.e+-]+",
    nc=r"[0-9.e+-]+",
    e=r"[0-9.e+-]+",
