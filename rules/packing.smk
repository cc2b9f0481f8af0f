# Packing generation: one cached packing per scene, reused by every run.


rule packing:
    output:
        packing="results/packings/{scene}.h5",
        perf="results/packings/{scene}.perf.json",
    params:
        scene=scene_params("packing"),
        seed=config["seed"],
    log:
        "results/logs/packings/{scene}.log",
    benchmark:
        "results/benchmarks/packings/{scene}.tsv"
    threads: scene_threads
    resources:
        mem_mb=2000,
        runtime=60,
    script:
        "scripts/rule.py"
