# micromacro: packing -> DEM shear -> coarse-graining -> fits -> figures.
# Reads like a table of contents; every rule calls one function of micromacro.pipeline, the generic
# rules for every scene, rules/scenes.smk for what each scene declares (micromacro.scenes).
from snakemake.utils import min_version

min_version("9.0")


# A config file given with --configfile replaces the default one instead of being merged into it
# (each of config/*.yaml is complete; merging would add the default's cost variants to the smoke
# and paper studies); --config key=value still overrides single keys.
if not workflow.overwrite_configfiles:

    configfile: "config/config.yaml"


from micromacro.config import validate

validate(config)  # fills defaults; a wrong key, type or range stops here naming the key


include: "rules/common.smk"
include: "rules/packing.smk"
include: "rules/simulate.smk"
include: "rules/coarsegrain.smk"
include: "rules/fit.smk"
include: "rules/scenes.smk"


rule all:
    default_target: True
    input:
        targets(config),
