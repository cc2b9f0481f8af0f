# Fits: the steady table of every run of a scene and the fits of its constitutive laws.


rule steady:
    input:
        fields=every_run("fields"),
        runs=every_run("runs"),
    output:
        table="results/fits/{scene}/steady.csv",
        fits="results/fits/{scene}/fits.json",
    params:
        scene=scene_params("steady"),
    log:
        "results/logs/fits/{scene}/steady.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "scripts/rule.py"
