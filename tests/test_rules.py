"""Rule plumbing: dispatch by rule name, errors naming the rule, atomic outputs, progress, provenance."""
import logging
import re
from pathlib import Path
from types import SimpleNamespace

import h5py
import pytest

from micromacro import pipeline
from micromacro.config import load
from micromacro.scenes import SCENES, declared_stages
from micromacro.scenes.base import resolve
from micromacro.io.atomic import atomic_h5, create_dataset, write_json
from micromacro.io.provenance import config_hash, provenance
from micromacro.progress import Progress


class Named(dict):
    """Stand-in for Snakemake's named lists (``.items()`` and ``len``)."""


ROOT = Path(__file__).resolve().parents[1]
SMOKE = load(ROOT / "config" / "smoke.yaml")


def job(rule, **fields):
    base = dict(input=Named(), output=Named(), params=Named(), wildcards=Named(), log=[], threads=1, config=SMOKE)
    base.update(fields)
    return SimpleNamespace(rule=rule, **base)


def test_every_rule_of_the_workflow_has_its_function():
    rules = ROOT / "rules"
    names = set(re.findall(r"^rule (\w+):", "".join(p.read_text() for p in rules.glob("*.smk")), re.M))
    assert names - {"all"} == set(pipeline.GENERIC)
    for path in ("smoke.yaml", "config.yaml", "paper.yaml"):
        for name in declared_stages(load(ROOT / "config" / path)):
            func, options = pipeline.rule_function(name, SMOKE)
            assert callable(func) and all(callable(resolve(ref)) for ref in options.values()), name


def test_every_scene_hook_resolves():
    for spec in SCENES.values():
        assert {"packing", "shear", "fields", "steady_row"} <= set(spec.hooks) <= {"packing", "shear", "fields",
                                                                                   "steady_row", "material"}
        assert all(callable(spec.hook(name)) for name in spec.hooks)
        assert hasattr(resolve(spec.scene), "from_config")


def test_unknown_rule_is_named():
    with pytest.raises(pipeline.RuleError, match="rule no_such_rule"):
        pipeline.run_rule(job("no_such_rule"))


def test_failing_rule_names_rule_and_cause_and_logs_traceback(tmp_path):
    log = tmp_path / "rule.log"
    broken = job("fields", input=Named(run=str(tmp_path / "missing.h5")), output=Named(fields=str(tmp_path / "f.h5")),
                 params=Named(scene={}), wildcards=Named(scene="plane_shear", run="v1"), log=[str(log)])
    with pytest.raises(pipeline.RuleError, match="rule fields: CorruptArtifact"):
        pipeline.run_rule(broken)
    assert "Traceback" in log.read_text()
    assert not (tmp_path / "f.h5").exists()


def test_interrupted_write_leaves_no_artifact(tmp_path):
    target = tmp_path / "a.h5"
    with pytest.raises(RuntimeError):
        with atomic_h5(target) as h5:
            create_dataset(h5, "x", [1.0, 2.0])
            raise RuntimeError("interrupted")
    assert list(tmp_path.iterdir()) == []
    with atomic_h5(target) as h5:
        create_dataset(h5, "x", [1.0, 2.0])
    with h5py.File(target) as h5:
        assert list(h5["x"][()]) == [1.0, 2.0]
    assert [p.name for p in tmp_path.iterdir()] == ["a.h5"]


def test_json_is_sorted_and_stable(tmp_path):
    write_json(tmp_path / "a.json", {"b": 1, "a": [1.5]})
    write_json(tmp_path / "b.json", {"a": [1.5], "b": 1})
    assert (tmp_path / "a.json").read_bytes() == (tmp_path / "b.json").read_bytes()


def test_provenance_hash_depends_only_on_values():
    a, b = {"x": 1, "y": {"z": 2}}, {"y": {"z": 2}, "x": 1}
    assert config_hash(a) == config_hash(b) != config_hash({"x": 2, "y": {"z": 2}})
    record = provenance(a, seed=3, steps=10)
    assert record["seed"] == 3 and record["stats"] == {"steps": 10}
    assert record["code_version"] and "numba" in record["packages"]


def test_progress_reports_rate_and_eta(caplog):
    now = [0.0]
    logger = logging.getLogger("progress-test")
    logger.propagate = True
    progress = Progress(logger, "run", total_steps=1000, n_particles=10, interval=5.0, clock=lambda: now[0])
    with caplog.at_level(logging.INFO, logger="progress-test"):
        now[0] = 1.0
        progress.update(100, 0.1)  # within the interval: silent
        now[0] = 10.0
        progress.update(500, 0.5)
    assert len(caplog.records) == 1
    message = caplog.records[0].getMessage()
    assert "step 500/1000" in message and "500 particle-steps/s" in message and "ETA 10 s" in message
