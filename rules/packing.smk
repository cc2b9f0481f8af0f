# Packing generation: one cached packing per scene, reused by every run.


rule plane_shear_packing:
    output:
        packing="results/packings/plane_shear.h5",
        perf="results/packings/plane_shear.perf.json",
    params:
        scene=stage_params(config, "plane_shear", "packing"),
        seed=config["seed"],
    log:
        "results/logs/packings/plane_shear.log",
    benchmark:
        "results/benchmarks/packings/plane_shear.tsv"
    threads: config["threads"]
    resources:
        mem_mb=2000,
        runtime=60,
    script:
        "scripts/rule.py"


rule inertial_shear_packing:
    output:
        packing="results/packings/inertial_shear.h5",
        perf="results/packings/inertial_shear.perf.json",
    params:
        scene=stage_params(config, "inertial_shear", "packing"),
        seed=config["seed"],
    log:
        "results/logs/packings/inertial_shear.log",
    benchmark:
        "results/benchmarks/packings/inertial_shear.tsv"
    threads: IS["threads"]
    resources:
        mem_mb=2000,
        runtime=60,
    script:
        "scripts/rule.py"


rule inertial_shear_rcp:
    output:
        rcp="results/packings/inertial_shear_rcp.json",
        perf="results/packings/inertial_shear_rcp.perf.json",
    params:
        scene=stage_params(config, "inertial_shear", "rcp"),
        seed=config["seed"],
    log:
        "results/logs/packings/inertial_shear_rcp.log",
    benchmark:
        "results/benchmarks/packings/inertial_shear_rcp.tsv"
    threads: IS["threads"]
    resources:
        mem_mb=2000,
        runtime=60,
    script:
        "scripts/rule.py"
