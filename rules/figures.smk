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
