# Coarse-graining: continuum profiles of the steady window of each run.


rule plane_shear_fields:
    input:
        run="results/runs/plane_shear/v{velocity}.h5",
    output:
        fields="results/fields/plane_shear/v{velocity}.h5",
    params:
        scene=stage_params(config, "plane_shear", "fields"),
    log:
        "results/logs/fields/plane_shear/v{velocity}.log",
    benchmark:
        "results/benchmarks/fields/plane_shear/v{velocity}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "scripts/rule.py"


rule inertial_shear_fields:
    input:
        run="results/runs/inertial_shear/I{inertial}.h5",
    output:
        fields="results/fields/inertial_shear/I{inertial}.h5",
    params:
        scene=stage_params(config, "inertial_shear", "fields"),
    log:
        "results/logs/fields/inertial_shear/I{inertial}.log",
    benchmark:
        "results/benchmarks/fields/inertial_shear/I{inertial}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "scripts/rule.py"


rule plane_shear_transient:
    input:
        run="results/runs/plane_shear/v{velocity}.h5",
    output:
        transient="results/fields/plane_shear/transient_v{velocity}.h5",
    params:
        scene=stage_params(config, "plane_shear", "transient"),
    log:
        "results/logs/fields/plane_shear/transient_v{velocity}.log",
    benchmark:
        "results/benchmarks/fields/plane_shear/transient_v{velocity}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "scripts/rule.py"
