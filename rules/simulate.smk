# Shear simulations: one DEM run per scene and driving velocity.


rule plane_shear_run:
    input:
        packing="results/packings/plane_shear.h5",
    output:
        run="results/runs/plane_shear/v{velocity}.h5",
        perf="results/runs/plane_shear/v{velocity}.perf.json",
    params:
        scene=stage_params(config, "plane_shear", "run"),
    log:
        "results/logs/runs/plane_shear/v{velocity}.log",
    benchmark:
        "results/benchmarks/runs/plane_shear/v{velocity}.tsv"
    threads: config["threads"]
    resources:
        mem_mb=4000,
        runtime=240,
    script:
        "scripts/rule.py"
