"""The runner: recovery of known parameters, the reliability verdict, input errors, joint fits, JSON."""
import json
from types import SimpleNamespace

import lmfit
import numpy as np
import pytest

from micromacro.fits import laws
from micromacro.fits.models import LAWS
from micromacro.fits.report import Dataset, _verdict, fit, fit_joint
from tests.fits.cases import CASES, synthetic


@pytest.mark.parametrize("name", sorted(LAWS))
def test_recovers_known_parameters_within_3_sigma(name):
    x, y, yerr, fix = synthetic(name)
    report = fit(name, x, y, yerr=yerr, fix=fix)
    assert report.reliable, report.why
    for p, true in CASES[name]["params"].items():
        if p in fix or p in LAWS[name].fixed:
            assert report.values[p] == true
            continue
        assert abs(report.values[p] - true) < 3 * report.stderr[p], (p, report.values[p], report.stderr[p])


def test_alpha_fixed_at_one_for_comparison():
    l = np.geomspace(1e-3, 20.0, 40)
    y = laws.stretched_exp(l, 0.15, 0.05, 1.0) + np.random.default_rng(3).normal(0, 0.003, l.size)
    free = fit("stretched_exp", l, y, yerr=np.full(l.size, 0.003))
    fixed = fit("stretched_exp", l, y, yerr=np.full(l.size, 0.003), fix={"alpha": 1})
    assert fixed.reliable and not fixed.result.params["alpha"].vary
    assert fixed.to_dict()["params"]["alpha"] == {**fixed.to_dict()["params"]["alpha"], "value": 1.0, "stderr": None}
    assert abs(free.values["alpha"] - 1.0) < 3 * free.stderr["alpha"]


def test_unweighted_fit_scales_errors_and_says_so():
    x, y, _, _ = synthetic("mu_I")
    report = fit("mu_I", x, y)
    d = report.to_dict()
    assert d["weights"].startswith("none") and "redchi" in d["stderr_from"]
    assert abs(report.values["mu_s"] - 0.15) < 3 * report.stderr["mu_s"]


def test_too_few_points():
    x, y, yerr, _ = synthetic("mu_I")
    report = fit("mu_I", x[::8], y[::8], yerr=yerr[::8])
    assert not report.reliable
    assert any("5 points for 3 free parameters" in w for w in report.why)


@pytest.mark.parametrize("n", [1, 2])
def test_fewer_points_than_parameters_is_reported_not_raised(n, tmp_path):
    report = fit("mu_I", np.geomspace(0.01, 0.1, n), np.full(n, 0.3))
    assert report.why[:2] == [f"{n} points for 3 free parameters (need at least 6)",
                              "not fitted: fewer points than free parameters"]
    assert report.write(tmp_path / "r.json")["params"]["mu_s"]["stderr"] is None


def test_flat_range_of_I():
    I = np.linspace(0.05, 0.0502, 30)
    y = laws.mu_I(I, 0.15, 0.42, 0.06) + np.random.default_rng(1).normal(0, 0.004, I.size)
    report = fit("mu_I", I, y, yerr=np.full(I.size, 0.004))
    assert not report.reliable
    assert any("exceeds |value|" in w or "not estimable" in w or "correlate" in w for w in report.why)


def test_parameter_stuck_at_bound():
    theta = np.linspace(0, np.pi, 36, endpoint=False)
    y = laws.fourier_contact(theta, 1.3, 2.4) + np.random.default_rng(1).normal(0, 0.003, theta.size)
    report = fit("fourier_contact", theta, y)
    assert not report.reliable
    assert any(w.startswith("a_c = 1 sits at its bound 1") for w in report.why)


def test_stderr_exceeding_value():
    F = np.linspace(0.02, 0.2, 40)
    y = 0.1 + np.random.default_rng(2).normal(0, 0.01, F.size)
    report = fit("mu_fabric", F, y, yerr=np.full(F.size, 0.01))
    assert any(w.startswith("stderr of b") for w in report.why)


def test_strong_correlation():
    F = np.linspace(10.0, 11.0, 20)
    y = laws.mu_fabric(F, 5.0, 1.38) + np.random.default_rng(0).normal(0, 0.01, F.size)
    report = fit("mu_fabric", F, y, yerr=np.full(F.size, 0.01))
    assert report.why == [f"mu_iso and b correlate at {report.free[0].correl['b']:+.4f}"]


def test_needs_fix_reported_when_free():
    x, y, yerr, _ = synthetic("mu_tail")
    report = fit("mu_tail", x, y, yerr=yerr)
    assert not report.reliable
    assert any(w.startswith("mu0 is free") for w in report.why)
    x, y, yerr, _ = synthetic("fourier_tangential")
    assert not fit("fourier_tangential", x, y, yerr=yerr).reliable


def test_not_converged_is_unreliable():
    params = lmfit.Parameters()
    params.add("mu_s", value=0.15, min=0)
    params["mu_s"].stderr = 0.01
    result = SimpleNamespace(params=params, ndata=40, success=False, message="too many evaluations", nfev=2000)
    assert _verdict(LAWS["mu_I"], result, ()) == ["minimiser did not converge: too many evaluations"]


@pytest.mark.parametrize("where, match", [("y", r"^y has NaN at rows \[3\]"), ("x", r"^x \(I\) has NaN")])
def test_nan_raises_naming_the_array(where, match):
    x, y, yerr, _ = synthetic("mu_I")
    (y if where == "y" else x)[3] = np.nan
    with pytest.raises(ValueError, match=match):
        fit("mu_I", x, y, yerr=yerr)


def test_nan_names_the_column():
    (I, p), y, _, _ = synthetic("mu_I_soft")
    p[[2, 7]] = np.nan
    with pytest.raises(ValueError, match=r"column 'pstar_col' \(x \(pstar\)\) has NaN at rows \[2, 7\]"):
        fit("mu_I_soft", [I, p], y, columns={"x": ["I_col", "pstar_col"], "y": "mu"})


@pytest.mark.parametrize("kwargs, match", [
    (dict(yerr=np.zeros(40)), "yerr must be > 0"),
    (dict(fix={"nope": 1}), "cannot fix 'nope'"),
    (dict(fix={"mu_s": -1}), "outside its bounds"),
    (dict(fix={"mu_s": 0.1, "mu_2": 0.4, "I0": 0.05}), "nothing to fit"),
])
def test_bad_arguments_raise(kwargs, match):
    x, y, _, _ = synthetic("mu_I")
    with pytest.raises(ValueError, match=match):
        fit("mu_I", x, y, **kwargs)


def test_outside_domain_and_shape_errors():
    with pytest.raises(ValueError, match="outside the domain of force_pdf"):
        fit("force_pdf", np.linspace(-1, 3, 20), np.ones(20))
    with pytest.raises(ValueError, match="takes 2 x arrays"):
        fit("mu_I_soft", np.ones(20), np.ones(20))
    with pytest.raises(ValueError, match="has 19 values, y has 20"):
        fit("mu_I", np.ones(19), np.ones(20))


def _pressure_levels(seed=7):
    """mu(I) at three pressure levels: one mu_s, mu_2 and I0 varying with the level."""
    rng = np.random.default_rng(seed)
    I = np.geomspace(1e-3, 1.0, 30)
    truth = {"p100": (0.40, 0.05), "p200": (0.45, 0.07), "p400": (0.50, 0.09)}
    sets = [Dataset(I, laws.mu_I(I, 0.14, mu2, I0) + rng.normal(0, 0.003, I.size), np.full(I.size, 0.003), label)
            for label, (mu2, I0) in truth.items()]
    return sets, truth


def test_joint_fit_shared_mu_s():
    sets, truth = _pressure_levels()
    report = fit_joint("mu_I", sets, shared=["mu_s"])
    assert report.reliable, report.why
    assert set(report.values) == {"mu_s", "mu_2_p100", "mu_2_p200", "mu_2_p400", "I0_p100", "I0_p200", "I0_p400"}
    assert abs(report.values["mu_s"] - 0.14) < 3 * report.stderr["mu_s"]
    for label, (mu2, I0) in truth.items():
        assert abs(report.values[f"mu_2_{label}"] - mu2) < 3 * report.stderr[f"mu_2_{label}"]
        assert abs(report.values[f"I0_{label}"] - I0) < 3 * report.stderr[f"I0_{label}"]
    d = report.to_dict()
    assert d["shared"] == ["mu_s"] and d["n_points"] == 90
    assert [s["label"] for s in d["datasets"]] == ["p100", "p200", "p400"]
    assert d["datasets"][1]["params"] == {"mu_s": "mu_s", "mu_2": "mu_2_p200", "I0": "I0_p200"}
    assert report.eval(np.array([1e9]), dataset=2)[0] == pytest.approx(report.values["mu_2_p400"], rel=1e-6)


def test_joint_fix_by_full_name():
    sets, _ = _pressure_levels()
    report = fit_joint("mu_I", sets, shared=["mu_s"], fix={"mu_2_p100": 0.40})
    assert not report.result.params["mu_2_p100"].vary and report.result.params["mu_2_p200"].vary


def test_joint_tail_with_mu0_fixed_per_pressure():
    """Eq. 22 at three pressures, alpha and I* shared (seed 003 finds them pressure independent).

    Each mu0 comes from that level's mu(I) fit; left free, the ratio of intercept
    to slope (1/alpha - ln I*) is all the curves share, and the fit says so.
    """
    rng = np.random.default_rng(11)
    I = np.geomspace(1e-5, 0.01, 30)
    mu0s = {"top": 0.12, "mid": 0.14, "bottom": 0.16}
    sets = [Dataset(I, laws.mu_tail(I, m, 0.05, 0.01) + rng.normal(0, 0.001, I.size), np.full(I.size, 0.001), k)
            for k, m in mu0s.items()]
    report = fit_joint("mu_tail", sets, shared=["alpha", "Istar"], fix={f"mu0_{k}": m for k, m in mu0s.items()})
    assert report.reliable, report.why
    assert abs(report.values["alpha"] - 0.05) < 3 * report.stderr["alpha"]
    assert abs(report.values["Istar"] - 0.01) < 3 * report.stderr["Istar"]
    free = fit_joint("mu_tail", sets, shared=["alpha", "Istar"])
    assert any(w.startswith("mu0 is free") for w in free.why)


def test_joint_argument_errors():
    sets, _ = _pressure_levels()
    with pytest.raises(ValueError, match="cannot share"):
        fit_joint("mu_I", sets, shared=["mu_x"])
    with pytest.raises(ValueError, match="unique"):
        fit_joint("mu_I", [sets[0], sets[0]])
    with pytest.raises(ValueError, match="every dataset or for none"):
        fit_joint("mu_I", [sets[0], sets[1]._replace(yerr=None)])


def test_json_report_is_complete_and_deterministic(tmp_path):
    x, y, yerr, _ = synthetic("mu_I")
    first = fit("mu_I", x, y, yerr=yerr).write(tmp_path / "a.json")
    fit("mu_I", x.copy(), y.copy(), yerr=yerr.copy()).write(tmp_path / "b.json")
    assert (tmp_path / "a.json").read_bytes() == (tmp_path / "b.json").read_bytes()
    d = json.loads((tmp_path / "a.json").read_text())
    assert d == json.loads(json.dumps(first))
    for key in ("model", "formula", "source", "params", "correlations", "redchi", "n_points", "datasets",
                "weights", "reliable", "why"):
        assert key in d
    assert set(d["params"]) == {"mu_s", "mu_2", "I0"}
    assert all({"value", "stderr", "bounds", "vary"} <= set(v) for v in d["params"].values())
    assert d["datasets"][0]["x"]["I"] == {"column": "I", "min": float(x.min()), "max": float(x.max())}
    assert d["correlations"]["mu_s"]["I0"] == d["correlations"]["I0"]["mu_s"]
    assert d["reliable"] is True and d["why"] == []


def test_unreliable_report_writes_null_not_nan(tmp_path):
    x, y, yerr, _ = synthetic("mu_tail")
    fit("mu_tail", x[:4], y[:4], yerr=yerr[:4]).write(tmp_path / "r.json")
    text = (tmp_path / "r.json").read_text()
    assert "NaN" not in text and "Infinity" not in text
    assert json.loads(text)["reliable"] is False
