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


rule inertial_shear_steady:
    input:
        fields=expand("results/fields/inertial_shear/I{inertial}.h5", inertial=IS_INERTIAL),
        runs=expand("results/runs/inertial_shear/I{inertial}.h5", inertial=IS_INERTIAL),
    output:
        table="results/fits/inertial_shear/steady.csv",
        fits="results/fits/inertial_shear/fits.json",
        angles=report("results/tables/s2_table1_angles.csv", caption="captions/s2_table1_angles.rst",
                      category=S2_CATEGORY),
    params:
        scene=stage_params(config, "inertial_shear", "steady"),
    log:
        "results/logs/fits/inertial_shear/steady.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "scripts/rule.py"


rule inertial_shear_compare:
    input:
        table="results/fits/inertial_shear/steady.csv",
        fits="results/fits/inertial_shear/fits.json",
        rcp="results/packings/inertial_shear_rcp.json",
        probes=expand("results/runs/inertial_shear/probes/{name}.json", name=IS_PROBES),
        rigid=expand("results/runs/inertial_shear/rigid/k{kappa}.json", kappa=IS_RIGID),
    output:
        table=report("results/tables/s2_vs_paper.csv", caption="captions/s2_vs_paper.rst", category=S2_CATEGORY),
    params:
        scene=stage_params(config, "inertial_shear", "compare"),
    log:
        "results/logs/fits/inertial_shear/compare.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "scripts/rule.py"


rule s1_vs_paper:
    input:
        transient=f"results/fields/plane_shear/transient_v{PS_TRANSIENT}.h5",
        table="results/fits/plane_shear/steady.csv",
        fits="results/fits/plane_shear/mu_I.json",
    output:
        table=report("results/tables/s1_vs_paper.csv", caption="captions/s1_vs_paper.rst",
                     category="S1 plane shear (seed 002)"),
    params:
        scene=stage_params(config, "plane_shear", "compare"),
    log:
        "results/logs/tables/s1_vs_paper.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "scripts/rule.py"
