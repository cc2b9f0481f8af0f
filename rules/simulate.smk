# Shear simulations: the runs each scene declares, from its packing or from the run they continue.


rule run:
    input:
        start=run_start,
    output:
        run="results/runs/{scene}/{run}.h5",
        perf="results/runs/{scene}/{run}.perf.json",
    params:
        scene=scene_params("run"),
        run=run_params,
        chunks=config["work_chunks"],
    log:
        "results/logs/runs/{scene}/{run}.log",
    benchmark:
        "results/benchmarks/runs/{scene}/{run}.tsv"
    threads: scene_threads
    resources:
        mem_mb=4000,
        runtime=240,
    script:
        "scripts/rule.py"
