# Figures: one rule per figure, named after the paper's figure it reproduces.


rule s1_fig13_mu_I:
    input:
        table="results/fits/plane_shear/steady.csv",
        fits="results/fits/plane_shear/mu_I.json",
    output:
        figure=report(
            "results/figures/s1_fig13_mu_I.png",
            caption="captions/s1_fig13_mu_I.rst",
            category="S1 plane shear (seed 002)",
        ),
        pdf="results/figures/s1_fig13_mu_I.pdf",
    log:
        "results/logs/figures/s1_fig13_mu_I.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "scripts/rule.py"


rule s2_fig02_velocity:
    input:
        fields=expand("results/fields/inertial_shear/I{inertial}.h5", inertial=IS_INERTIAL),
        table=S2_TABLE,
    output:
        **s2_figure("s2_fig02_velocity"),
    log:
        "results/logs/figures/s2_fig02_velocity.log",
    script:
        "scripts/rule.py"


rule s2_fig03_delta:
    input:
        table=S2_TABLE,
        angles="results/tables/s2_table1_angles.csv",
    output:
        **s2_figure("s2_fig03_delta"),
    log:
        "results/logs/figures/s2_fig03_delta.log",
    script:
        "scripts/rule.py"


rule s2_fig04_mu_I:
    input:
        table=S2_TABLE,
        fits=S2_FITS,
    output:
        **s2_figure("s2_fig04_mu_I"),
    log:
        "results/logs/figures/s2_fig04_mu_I.log",
    script:
        "scripts/rule.py"


rule s2_fig05_nu_I:
    input:
        table=S2_TABLE,
        fits=S2_FITS,
        rcp="results/packings/inertial_shear_rcp.json",
    output:
        **s2_figure("s2_fig05_nu_I"),
    log:
        "results/logs/figures/s2_fig05_nu_I.log",
    script:
        "scripts/rule.py"


rule s2_fig06_network:
    input:
        runs=S2_RUNS,
    output:
        **s2_figure("s2_fig06_network"),
    log:
        "results/logs/figures/s2_fig06_network.log",
    script:
        "scripts/rule.py"


rule s2_fig07_connectivity:
    input:
        table=S2_TABLE,
    output:
        **s2_figure("s2_fig07_connectivity"),
    log:
        "results/logs/figures/s2_fig07_connectivity.log",
    script:
        "scripts/rule.py"


rule s2_fig09_polar:
    input:
        runs=S2_RUNS,
    output:
        **s2_figure("s2_fig09_polar"),
    params:
        scene=stage_params(config, "inertial_shear", "fields"),
    log:
        "results/logs/figures/s2_fig09_polar.log",
    script:
        "scripts/rule.py"


rule s2_fig10_mu_anisotropy:
    input:
        table=S2_TABLE,
    output:
        **s2_figure("s2_fig10_mu_anisotropy"),
    log:
        "results/logs/figures/s2_fig10_mu_anisotropy.log",
    script:
        "scripts/rule.py"


rule s2_fig11_anisotropy:
    input:
        table=S2_TABLE,
    output:
        **s2_figure("s2_fig11_anisotropy"),
    log:
        "results/logs/figures/s2_fig11_anisotropy.log",
    script:
        "scripts/rule.py"


rule s2_cost_accuracy:
    input:
        table=S2_TABLE,
        perf=expand("results/runs/inertial_shear/I{inertial}.perf.json", inertial=IS_INERTIAL),
    output:
        **s2_figure("s2_cost_accuracy"),
    log:
        "results/logs/figures/s2_cost_accuracy.log",
    script:
        "scripts/rule.py"


rule s2_stability:
    input:
        probes=expand("results/runs/inertial_shear/probes/{name}.json", name=IS_PROBES),
    output:
        **s2_figure("s2_stability"),
    params:
        scene=stage_params(config, "inertial_shear", "compare"),
    log:
        "results/logs/figures/s2_stability.log",
    script:
        "scripts/rule.py"


rule s1_fig02_flow:
    input:
        transient=f"results/fields/plane_shear/transient_v{PS_TRANSIENT}.h5",
    output:
        figure=report(
            "results/figures/s1_fig02_flow.png",
            caption="captions/s1_fig02_flow.rst",
            category="S1 plane shear (seed 002)",
        ),
        pdf="results/figures/s1_fig02_flow.pdf",
    log:
        "results/logs/figures/s1_fig02_flow.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    script:
        "scripts/rule.py"


rule s1_fig04_dilatancy:
    input:
        transient=f"results/fields/plane_shear/transient_v{PS_TRANSIENT}.h5",
    output:
        figure=report(
            "results/figures/s1_fig04_dilatancy.png",
            caption="captions/s1_fig04_dilatancy.rst",
            category="S1 plane shear (seed 002)",
        ),
        pdf="results/figures/s1_fig04_dilatancy.pdf",
    log:
        "results/logs/figures/s1_fig04_dilatancy.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    script:
        "scripts/rule.py"


rule s1_fig05_plate:
    input:
        transient=f"results/fields/plane_shear/transient_v{PS_TRANSIENT}.h5",
    output:
        figure=report(
            "results/figures/s1_fig05_plate.png",
            caption="captions/s1_fig05_plate.rst",
            category="S1 plane shear (seed 002)",
        ),
        pdf="results/figures/s1_fig05_plate.pdf",
    log:
        "results/logs/figures/s1_fig05_plate.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    script:
        "scripts/rule.py"


rule s1_fig06_stress:
    input:
        transient=f"results/fields/plane_shear/transient_v{PS_TRANSIENT}.h5",
    output:
        figure=report(
            "results/figures/s1_fig06_stress.png",
            caption="captions/s1_fig06_stress.rst",
            category="S1 plane shear (seed 002)",
        ),
        pdf="results/figures/s1_fig06_stress.pdf",
    log:
        "results/logs/figures/s1_fig06_stress.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    script:
        "scripts/rule.py"


rule s1_fig07_network:
    input:
        transient=f"results/fields/plane_shear/transient_v{PS_TRANSIENT}.h5",
        run=f"results/runs/plane_shear/v{PS_TRANSIENT}.h5",
    output:
        figure=report(
            "results/figures/s1_fig07_network.png",
            caption="captions/s1_fig07_network.rst",
            category="S1 plane shear (seed 002)",
        ),
        pdf="results/figures/s1_fig07_network.pdf",
    log:
        "results/logs/figures/s1_fig07_network.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    script:
        "scripts/rule.py"


rule s1_fig08_anisotropy:
    input:
        transient=f"results/fields/plane_shear/transient_v{PS_TRANSIENT}.h5",
    output:
        figure=report(
            "results/figures/s1_fig08_anisotropy.png",
            caption="captions/s1_fig08_anisotropy.rst",
            category="S1 plane shear (seed 002)",
        ),
        pdf="results/figures/s1_fig08_anisotropy.pdf",
    log:
        "results/logs/figures/s1_fig08_anisotropy.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    script:
        "scripts/rule.py"


rule s1_fig10_velocities:
    input:
        transients=expand("results/fields/plane_shear/transient_v{velocity}.h5", velocity=PS_VELOCITIES),
    output:
        figure=report(
            "results/figures/s1_fig10_velocities.png",
            caption="captions/s1_fig10_velocities.rst",
            category="S1 plane shear (seed 002)",
        ),
        pdf="results/figures/s1_fig10_velocities.pdf",
    log:
        "results/logs/figures/s1_fig10_velocities.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    script:
        "scripts/rule.py"


rule s1_fig11_anisotropy:
    input:
        transients=expand("results/fields/plane_shear/transient_v{velocity}.h5", velocity=PS_VELOCITIES),
        table="results/fits/plane_shear/steady.csv",
    output:
        figure=report(
            "results/figures/s1_fig11_anisotropy.png",
            caption="captions/s1_fig11_anisotropy.rst",
            category="S1 plane shear (seed 002)",
        ),
        pdf="results/figures/s1_fig11_anisotropy.pdf",
    log:
        "results/logs/figures/s1_fig11_anisotropy.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    script:
        "scripts/rule.py"


rule s1_fig12_network:
    input:
        runs=expand("results/runs/plane_shear/v{velocity}.h5", velocity=PS_VELOCITIES),
        table="results/fits/plane_shear/steady.csv",
    output:
        figure=report(
            "results/figures/s1_fig12_network.png",
            caption="captions/s1_fig12_network.rst",
            category="S1 plane shear (seed 002)",
        ),
        pdf="results/figures/s1_fig12_network.pdf",
    log:
        "results/logs/figures/s1_fig12_network.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    script:
        "scripts/rule.py"


rule s1_cost_accuracy:
    input:
        summaries=expand("results/cost/plane_shear/{variant}.json", variant=PS_COST),
        perfs=expand("results/cost/plane_shear/{variant}.perf.json", variant=PS_COST),
        transient=f"results/fields/plane_shear/transient_v{PS_COST_VELOCITY}.h5",
        perf=f"results/runs/plane_shear/v{PS_COST_VELOCITY}.perf.json",
    output:
        figure=report(
            "results/figures/s1_cost_accuracy.png",
            caption="captions/s1_cost_accuracy.rst",
            category="S1 plane shear (seed 002)",
        ),
        pdf="results/figures/s1_cost_accuracy.pdf",
    params:
        scene=stage_params(config, "plane_shear", "cost"),
    log:
        "results/logs/figures/s1_cost_accuracy.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    script:
        "scripts/rule.py"
