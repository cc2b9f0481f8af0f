# Fits: steady rheology of each scene and its constitutive laws.


rule plane_shear_rheology:
    input:
        fields=expand("results/fields/plane_shear/v{velocity}.h5", velocity=PS_VELOCITIES),
        runs=expand("results/runs/plane_shear/v{velocity}.h5", velocity=PS_VELOCITIES),
    output:
        table="results/fits/plane_shear/steady.csv",
        fits="results/fits/plane_shear/mu_I.json",
    params:
        scene=stage_params(config, "plane_shear", "rheology"),
    log:
        "results/logs/fits/plane_shear/rheology.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "scripts/rule.py"
