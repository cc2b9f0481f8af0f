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
