# Coarse-graining: continuum fields of the steady window of each run.


rule fields:
    input:
        run="results/runs/{scene}/{run}.h5",
    output:
        fields="results/fields/{scene}/{run}.h5",
    params:
        scene=scene_params("fields"),
    log:
        "results/logs/fields/{scene}/{run}.log",
    benchmark:
        "results/benchmarks/fields/{scene}/{run}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "scripts/rule.py"
