# Names shared by the rules: the runs of each scene and the study's targets.
from micromacro.config import stage_params

PS = config["plane_shear"]
PS_VELOCITIES = [f"{v:g}" for v in PS["velocities"]]

FIGURES = [f"results/figures/{name}.png" for name in ["s1_fig13_mu_I"]] if PS["enabled"] else []
TABLES = []

wildcard_constraints:
    velocity=r"[0-9.]+",
