"""The scene registry: declarations the generic rules can serve without ambiguity."""
from pathlib import Path

import pytest

from micromacro.config import load, stage_params
from micromacro.pipeline import GENERIC
from micromacro.scenes import SCENES, declared_stages, is_product, targets

CONFIGS = [Path(__file__).resolve().parents[1] / "config" / name for name in ("config.yaml", "smoke.yaml", "paper.yaml")]


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.name)
def test_declarations_are_unique_and_read_only_their_keys(path):
    config = load(path)
    names = [stage.name for spec in SCENES.values() for stage in spec.stages(config)]
    assert len(names) == len(set(names)) and not set(names) & set(GENERIC)
    for spec in SCENES.values():
        runs = [run.name for run in spec.runs(config[spec.name])]
        assert len(runs) == len(set(runs)) and all("/" not in name for name in runs)
        assert all(run.start in runs for run in spec.runs(config[spec.name]) if run.start is not None)
        for stage in spec.keys:
            assert set(stage_params(config, spec.name, stage)) <= set(config[spec.name])
    assert len(declared_stages(config)) == len(names)


def test_targets_are_the_figures_and_tables_of_the_enabled_scenes():
    config = load(CONFIGS[0])
    every = targets(config)
    assert "results/tables/s1_vs_paper.csv" in every and "results/figures/s2_fig09_polar.png" in every
    config["inertial_shear"]["enabled"] = False
    assert {p for p in every if "s2_" not in p} == set(targets(config))
    products = [s for s in declared_stages(config).values() if is_product(s)]
    assert all(s.report and s.report[0] == f"captions/{s.name}.rst" for s in products)


def test_logs_and_benchmarks_mirror_the_first_output():
    stage = declared_stages(load(CONFIGS[0]))["inertial_shear_probe"]
    assert stage.mirror("logs", ".log") == "results/logs/runs/inertial_shear/probes/k{kappa}_n{nc}_e{e}.log"
    assert stage.mirror("benchmarks", ".tsv") == "results/benchmarks/runs/inertial_shear/probes/k{kappa}_n{nc}_e{e}.tsv"
