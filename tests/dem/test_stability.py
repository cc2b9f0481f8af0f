"""Validation 8: unstable steps are refused or stop with StabilityError and its diagnostics."""
import numpy as np
import pytest

from micromacro.dem import Box, ContactModel, Particles, Simulation, StabilityError


def _pair(v=1.0, dim=2, periodic=False):
    x = np.zeros((2, dim))
    x[1, 0] = 1.05
    vv = np.zeros((2, dim))
    vv[0, 0], vv[1, 0] = v, -v
    return Particles.create(x, 0.5, 1.0, v=vv), Box(-4 * np.ones(dim), 4 * np.ones(dim), (periodic,) * dim)


@pytest.mark.parametrize("kw", [{"n_c": 2}, {"n_c": 1.5}, {"dt": "half"}, {"dt": "more"}])
def test_large_dt_refused(kw):
    p, box = _pair()
    tc = Simulation(p, box, ContactModel(1e4)).t_c
    if "dt" in kw:
        kw = {"dt": tc / 2 if kw["dt"] == "half" else tc}
    with pytest.raises(StabilityError) as err:
        Simulation(p, box, ContactModel(1e4), **kw)
    assert err.value.dt_over_tc >= 0.5


def test_overlap_stops_run():
    p, box = _pair(v=30.0)  # far too fast for k_n: overlap grows beyond 10 % of d
    sim = Simulation(p, box, ContactModel(1e4))
    with pytest.raises(StabilityError) as err:
        sim.run(2000, every=100)
    e = err.value
    assert "overlap" in e.reason and e.max_overlap > 0.1 and 0 < e.step < 2000
    assert e.time == pytest.approx(e.step * sim.dt) and e.dt_over_tc == pytest.approx(1 / 50)


def test_leaving_domain_stops_run():
    p, box = _pair(v=-5.0)  # moving apart towards the non-periodic box faces
    sim = Simulation(p, box, ContactModel(1e4))
    with pytest.raises(StabilityError, match="left the domain"):
        sim.run(10_000)


def test_nan_stops_run():
    p, box = _pair(periodic=True)
    p.v[0, 1] = np.nan
    sim = Simulation(p, box, ContactModel(1e4))
    with pytest.raises(StabilityError, match="non-finite"):
        sim.run(10)
