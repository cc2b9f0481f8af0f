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


rule inertial_shear_run:
    input:
        start=lambda w: s2_start_of(w.inertial),
    output:
        run="results/runs/inertial_shear/I{inertial}.h5",
        perf="results/runs/inertial_shear/I{inertial}.perf.json",
    params:
        scene=stage_params(config, "inertial_shear", "run"),
        strain=lambda w: IS_RUNS[w.inertial]["strain"],
        start=lambda w: IS_RUNS[w.inertial]["start"],
    log:
        "results/logs/runs/inertial_shear/I{inertial}.log",
    benchmark:
        "results/benchmarks/runs/inertial_shear/I{inertial}.tsv"
    threads: IS["threads"]
    resources:
        mem_mb=4000,
        runtime=240,
    script:
        "scripts/rule.py"


rule inertial_shear_rigid:
    input:
        start=s2_start_of(IS_LOWEST),
        reference=f"results/runs/inertial_shear/I{IS_LOWEST}.h5",
    output:
        probe="results/runs/inertial_shear/rigid/k{kappa}.json",
        perf="results/runs/inertial_shear/rigid/k{kappa}.perf.json",
    params:
        scene=stage_params(config, "inertial_shear", "rigid"),
        inertial=IS_LOWEST,
        strain=IS_RUNS[IS_LOWEST]["strain"],
    log:
        "results/logs/runs/inertial_shear/rigid/k{kappa}.log",
    benchmark:
        "results/benchmarks/runs/inertial_shear/rigid/k{kappa}.tsv"
    threads: IS["threads"]
    resources:
        mem_mb=4000,
        runtime=240,
    script:
        "scripts/rule.py"


rule inertial_shear_probe:
    input:
        packing="results/packings/inertial_shear.h5",
    output:
        probe="results/runs/inertial_shear/probes/k{kappa}_n{nc}_e{e}.json",
        perf="results/runs/inertial_shear/probes/k{kappa}_n{nc}_e{e}.perf.json",
    params:
        scene=stage_params(config, "inertial_shear", "probe"),
    log:
        "results/logs/runs/inertial_shear/probes/k{kappa}_n{nc}_e{e}.log",
    benchmark:
        "results/benchmarks/runs/inertial_shear/probes/k{kappa}_n{nc}_e{e}.tsv"
    threads: IS["threads"]
    resources:
        mem_mb=2000,
        runtime=120,
    script:
        "scripts/rule.py"


rule plane_shear_cost:
    output:
        summary="results/cost/plane_shear/{variant}.json",
        perf="results/cost/plane_shear/{variant}.perf.json",
    params:
        scene=stage_params(config, "plane_shear", "cost"),
        seed=config["seed"],
    log:
        "results/logs/cost/plane_shear/{variant}.log",
    benchmark:
        "results/benchmarks/cost/plane_shear/{variant}.tsv"
    threads: config["threads"]
    resources:
        mem_mb=4000,
        runtime=60,
    script:
        "scripts/rule.py"
