# What each scene declares (micromacro.scenes): its own stages, then its figures and tables
# (the figure and table registry), one rule each from these two definitions.
for stage in declared_stages(config).values():
    if is_product(stage):
        continue

    rule:
        name:
            stage.name
        input:
            **stage.input,
        output:
            **stage.output,
        params:
            **stage.params,
        log:
            stage.mirror("logs", ".log"),
        benchmark:
            stage.mirror("benchmarks", ".tsv")
        threads: stage.threads
        resources:
            mem_mb=stage.mem_mb,
            runtime=stage.runtime,
        script:
            "scripts/rule.py"


for product in declared_stages(config).values():
    if not is_product(product):
        continue

    rule:
        name:
            product.name
        input:
            **product.input,
        output:
            **declared_outputs(product),
        params:
            **product.params,
        log:
            product.mirror("logs", ".log"),
        threads: 1
        resources:
            mem_mb=product.mem_mb,
            runtime=product.runtime,
        script:
            "scripts/rule.py"
