"""Every registered law is finite over its documented domain, and its lmfit Model works on its own."""
import numpy as np
import pytest

from micromacro.fits import laws
from micromacro.fits.models import LAWS, get_law
from tests.fits.cases import CASES, synthetic


def _samples(lo, hi):
    """Points spanning a closed interval, its finite ends included."""
    if np.isfinite(lo) and np.isfinite(hi):
        return np.linspace(lo, hi, 50)
    if np.isfinite(lo):
        return lo + np.concatenate([[0.0], np.geomspace(1e-12, 1e6, 60)])
    return np.concatenate([-np.geomspace(1e6, 1e-12, 60), [0.0], np.geomspace(1e-12, 1e6, 60)])


def test_every_law_has_a_case():
    assert set(CASES) == set(LAWS)


@pytest.mark.parametrize("name", sorted(LAWS))
@pytest.mark.parametrize("scale", [0.1, 1.0, 10.0])
def test_finite_over_domain(name, scale):
    law = LAWS[name]
    grids = np.meshgrid(*[_samples(*law.domain[x]) for x in law.x])
    params = {}
    for p, v in CASES[name]["params"].items():
        lo, hi = law.bounds[p]
        params[p] = float(np.clip(v * scale, lo, hi))
    with np.errstate(divide="raise", over="raise", invalid="raise", under="ignore"):
        values = law.func(*[g.ravel() for g in grids], **params)
    assert values.shape == grids[0].ravel().shape
    assert np.all(np.isfinite(values))


@pytest.mark.parametrize("name", sorted(LAWS))
def test_docstring_names_equation_source_and_domain(name):
    doc = LAWS[name].func.__doc__
    assert "Source: seed" in doc and "Domain:" in doc
    assert LAWS[name].source.startswith("seed ")


@pytest.mark.parametrize("name", sorted(LAWS))
def test_guess_inside_bounds(name):
    law = LAWS[name]
    x, y, _, fix = synthetic(name)
    params = law.model().guess(y, x, **fix)
    for p in law.params:
        assert params[p].min <= params[p].value <= params[p].max
        assert np.isfinite(params[p].value)


def test_lmfit_model_layer_fits_directly():
    x, y, yerr, _ = synthetic("mu_I")
    model = LAWS["mu_I"].model()
    result = model.fit(y, model.guess(y, x), I=x, weights=1 / yerr)
    assert result.success
    assert abs(result.params["I0"].value - 0.06) < 3 * result.params["I0"].stderr


def test_mu_I_is_finite_at_zero():
    assert laws.mu_I(0.0, 0.15, 0.42, 0.06) == pytest.approx(0.15)


def test_fdev_I_is_mu_I_form():
    I = np.geomspace(1e-4, 1, 9)
    assert np.array_equal(laws.fdev_I(I, 0.1, 0.17, 0.012), laws.mu_I(I, 0.1, 0.17, 0.012))


def test_unknown_law_names_it():
    with pytest.raises(ValueError, match="unknown law 'mu_X'.*mu_I"):
        get_law("mu_X")


def test_readme_lists_every_law():
    from pathlib import Path

    import micromacro.fits

    readme = (Path(micromacro.fits.__file__).parent / "README.md").read_text()
    for law in LAWS.values():
        assert f"| `{law.name}` |" in readme and law.source in readme
