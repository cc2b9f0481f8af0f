"""Config validation: defaults filled, every bad key, type or range named in the error."""
from pathlib import Path

import pytest

from micromacro.config import ConfigError, load, stage_params, validate
from micromacro.scenes import SCENES

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = [ROOT / "config" / name for name in ("config.yaml", "smoke.yaml", "paper.yaml")]


@pytest.mark.parametrize("path", CONFIGS)
def test_shipped_configs_validate(path):
    config = load(path)
    assert config["plane_shear"]["contact"]["kappa"] >= 10


def test_defaults_filled_into_empty_config():
    config = validate({})
    assert config["seed"] == 20261212
    assert config["plane_shear"]["coarse_grain"]["kernel"] == "gaussian"
    assert config["plane_shear"]["velocities"] == [0.5, 1.0, 1.5, 2.0, 2.5]


@pytest.mark.parametrize("bad, key", [
    ({"plane_shear": {"contact": {"kappa": 1}}}, "plane_shear.contact.kappa"),
    ({"plane_shear": {"kapa": 1}}, "'kapa' was unexpected"),
    ({"sede": 1}, "'sede' was unexpected"),
    ({"plane_shear": {"velocities": ["fast"]}}, "plane_shear.velocities.0"),
    ({"plane_shear": {"coarse_grain": {"kernel": "box"}}}, "plane_shear.coarse_grain.kernel"),
    ({"threads": 0}, "threads"),
    ({"inertial_shear": {"inertial_numbers": [0.1, 0.01], "continued": {"inertial_numbers": [0.05]}}},
     "inertial_shear.continued.inertial_numbers: each must be below"),
    ({"inertial_shear": {"inertial_numbers": [0.1], "continued": {"inertial_numbers": [0.01, 0.03]}}},
     "inertial_shear.continued.inertial_numbers: each must be below"),
    ({"inertial_shear": {"continued": {"kappas": [1e5]}}}, "inertial_shear.continued.kappas: the rigid-limit check"),
])
def test_bad_config_names_the_key(bad, key):
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        validate(bad)


@pytest.mark.parametrize("bad, message", [
    ({"plane_shear": {"contact": {"mu": float("nan")}}}, "plane_shear.contact.mu: nan is not a finite number"),
    ({"plane_shear": {"pressure": float("inf")}}, "plane_shear.pressure: inf is not a finite number"),
    ({"inertial_shear": {"contact": {"kappa": float("-inf")}}}, "inertial_shear.contact.kappa: -inf is not a finite number"),
    ({"plane_shear": {"velocities": [0.5, float("nan")]}}, "plane_shear.velocities.1: nan is not a finite number"),
    ({"threads": float("nan")}, "threads: nan is not a finite number"),  # a --config threads=nan override
])
def test_non_finite_number_is_refused_naming_the_key(bad, message):
    with pytest.raises(ConfigError) as err:
        validate(bad)
    assert str(err.value) == message


def test_non_finite_number_in_yaml_is_refused(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("plane_shear:\n  contact:\n    mu: .nan\n")
    with pytest.raises(ConfigError, match=r"^plane_shear\.contact\.mu: nan is not a finite number$"):
        load(path)
    with pytest.raises(ConfigError, match=r"^plane_shear\.velocities\.0: -inf is not a finite number$"):
        load(None, {"plane_shear": {"velocities": [float("-inf")]}})


def test_finite_numbers_pass():
    config = validate({"plane_shear": {"contact": {"mu": 0.0, "kappa": 1e12}, "velocities": [1e-9, 3.0]}})
    assert config["plane_shear"]["contact"]["mu"] == 0.0 and config["plane_shear"]["velocities"] == [1e-9, 3.0]


def test_stage_params_hold_only_what_the_stage_reads():
    config = load(CONFIGS[0])
    packing = stage_params(config, "plane_shear", "packing")
    assert "velocities" not in packing and "duration" not in packing
    assert stage_params(config, "plane_shear", "run")["duration"] == config["plane_shear"]["duration"]


def test_continued_runs_chain_down_from_the_sweep():
    section = validate({"inertial_shear": {"inertial_numbers": [0.2, 0.001, 0.01], "strain": 4.0,
                                           "continued": {"inertial_numbers": [3e-4, 1e-4], "strain": 1.5}}})["inertial_shear"]
    runs = {run.name: run for run in SCENES["inertial_shear"].runs(section)}
    assert all(runs[f"I{i}"].start is None and runs[f"I{i}"].params["strain"] == 4.0 for i in (0.2, 0.01, 0.001))
    assert (runs["I0.0003"].start, runs["I0.0003"].params) == ("I0.001", {"inertial": 3e-4, "strain": 1.5})
    assert runs["I0.0001"].start == "I0.0003"
    assert "strain" not in stage_params({"inertial_shear": section}, "inertial_shear", "run")  # per run: no reruns
