"""The deforming periodic box (Simulation.scale_box) and the barostat that holds sigma_yy with it."""
import numpy as np
import pytest

from micromacro.dem import Box, ContactModel, Particles, Simulation
from micromacro.dem.barostat import Barostat

KN = 1e4


def _sim(packing, rate=0.0, shift=0.0, factor=1.0):
    x, radius, L = packing
    x = x.copy()
    x[:, 1] *= factor
    L = np.array([L[0], L[1] * factor])
    v = np.zeros_like(x)
    v[:, 0] = rate * (x[:, 1] - 0.5 * L[1])
    p = Particles.create(x, radius, 1.0, rotation=False, v=v)
    box = Box((0, 0), L, (True, True), le_rate=rate, le_shift=shift)
    return Simulation(p, box, ContactModel(KN, kt_ratio=0.0, restitution=0.3, mu=0.0, tangential="none"), n_c=30,
                      skin=0.1)


def test_scale_box_is_affine_and_keeps_the_image_speed(packing2d):
    sim = _sim(packing2d, rate=0.05)
    sim.run(50)
    before = sim.snapshot()
    u, off = sim.box.le_rate * sim.box.length[1], sim.le_offset
    sim.scale_box(1, 1.01)
    after = sim.snapshot()
    np.testing.assert_allclose(after.x[:, 1] - after.box_lo[1], 1.01 * (before.x[:, 1] - before.box_lo[1]), rtol=1e-12)
    np.testing.assert_array_equal(after.x[:, 0], before.x[:, 0])
    np.testing.assert_array_equal(after.v, before.v)
    assert after.box_hi[1] - after.box_lo[1] == pytest.approx(1.01 * (before.box_hi[1] - before.box_lo[1]), rel=1e-14)
    assert sim.box.le_rate * sim.box.length[1] == pytest.approx(u, rel=1e-14)  # U kept, le_rate = U/L_y
    assert sim.le_offset == off  # the offset U t is continuous
    # the streaming profile le_rate (y - y_mid) is unchanged at every reduced height
    s = (after.x[:, 1] - after.box_lo[1]) / sim.box.length[1]
    prof_before = 0.05 * (before.x[:, 1] - before.box_lo[1] - 0.5 * (before.box_hi[1] - before.box_lo[1]))
    np.testing.assert_allclose(sim.box.le_rate * sim.box.length[1] * (s - 0.5), prof_before, atol=1e-15)


def test_scaled_box_finds_the_contacts_of_a_fresh_simulation(packing2d):
    """After a strain that changes the cell grid (rebuilt at once), the touching pairs and their branch vectors
    equal those of a simulation built on the strained state (the forces follow at the next step)."""
    sim = _sim(packing2d)
    sim.run(10)
    sim.scale_box(1, 1.15)  # the grid gains rows of cells
    assert sim._nl.nc[1] != _sim(packing2d)._nl.nc[1]
    state = sim.snapshot()
    fresh = Simulation(Particles.create(state.x, state.radius, 1.0, rotation=False, v=state.v),
                       Box(state.box_lo, state.box_hi, (True, True)), sim.model, dt=sim.dt, skin=0.1)
    a, b = sim.snapshot().contacts, fresh.snapshot().contacts
    assert len(a) == len(b) > 0
    np.testing.assert_array_equal(a.i, b.i)
    np.testing.assert_array_equal(a.j, b.j)
    np.testing.assert_allclose(a.branch, b.branch, rtol=1e-12, atol=1e-14)


def test_scale_box_refuses_what_it_cannot_strain(packing2d):
    sim = _sim(packing2d, rate=0.05)
    with pytest.raises(ValueError, match="flow direction"):
        sim.scale_box(0, 1.01)
    with pytest.raises(ValueError, match="positive and finite"):
        sim.scale_box(1, np.nan)
    with pytest.raises(ValueError, match="periodic axis"):
        sim.scale_box(2, 1.01)


def test_resume_after_box_strain_is_bitwise(packing2d):
    sim = _sim(packing2d, rate=0.05)
    baro = Barostat(0.5, KN, 1.0, gain=0.5, every=10)
    for _ in range(5):
        baro.update(sim)
        sim.run(10)
    copy = Simulation.from_state(sim.get_state())
    for s in (sim, copy):
        for _ in range(5):
            baro.update(s)
            s.run(10)
    a, b = sim.snapshot(), copy.snapshot()
    np.testing.assert_array_equal(a.x, b.x)
    np.testing.assert_array_equal(a.v, b.v)
    assert a.box_hi[1] == b.box_hi[1] and a.le_offset == b.le_offset


def test_offset_starts_from_le_shift():
    box = Box((0, 0), (10.0, 8.0), (True, True), le_rate=0.5, le_shift=3.0)
    assert box.le_offset(0.0) == 3.0
    assert box.le_offset(2.0) == pytest.approx(np.mod(3.0 + 0.5 * 8.0 * 2.0, 10.0))


def _servoed_stress(sim, baro, updates=900, settle=600):
    """σ_yy at each barostat update after the first ``settle`` of ``updates`` (20 steps apart)."""
    syy = []
    for k in range(updates):
        m = baro.update(sim)
        sim.run(20)
        if k >= settle:
            syy.append(m["stress"][1, 1])
    return np.array(syy)


def test_barostat_holds_an_elastic_packing_at_its_pressure(packing2d):
    """Known answer: a jammed elastic packing, no shear, started 3 % too dense; the servo brings the mean
    normal stress sigma_yy to the set p (to within 0.2 %; after a plastic relaxation of ~400 updates)."""
    sim = _sim(packing2d, factor=0.97)
    target = 2e-3 * KN
    baro = Barostat(target, KN, np.sqrt(target), gain=0.5, every=20)
    syy = _servoed_stress(sim, baro)
    assert np.mean(syy) == pytest.approx(target, rel=2e-3)
    assert np.std(syy) < 0.01 * target  # settled, not oscillating


def test_barostat_holds_a_3d_elastic_packing_at_its_pressure():
    """Known answer in 3D (the rheometer's spheres): a periodic packing of 300 spheres squeezed to φ = 0.66
    (p* = p d/k_n ≈ 0.03) under a servo with the 3D modulus k_n/⟨d⟩ set at p* = 2·10⁻³: the box expands and
    σ_yy settles at p (within 0.5 %), steadily."""
    from micromacro.dem.prepare import random_packing

    x, radius, L = random_packing(300, 3, 0.66, seed=2, stages=6, steps=150)
    sim = Simulation(Particles.create(x, radius, 1.0, rotation=False), Box(np.zeros(3), L, (True,) * 3),
                     ContactModel(KN, kt_ratio=0.0, restitution=0.3, mu=0.0, tangential="none"), n_c=30, skin=0.1)
    d = 2 * radius.mean()
    target = 2e-3 * KN / d
    assert sim.measure()["stress"][1, 1] > 5 * target  # starts far above p
    baro = Barostat(target, KN / d, np.sqrt(target), gain=0.5, every=20)
    syy = _servoed_stress(sim, baro)
    assert np.mean(syy) == pytest.approx(target, rel=5e-3)
    assert np.std(syy) < 0.01 * target
    assert sim.box.length[1] > L[1] and np.all(sim.box.length[[0, 2]] == L[[0, 2]])  # only L_y moved


def test_barostat_law_and_its_speed_limit():
    baro = Barostat(1.0, 100.0, 2.0, gain=0.5, every=10, limit=1.0)
    assert baro.strain(1.2, 5.0, 1e-3) == pytest.approx(0.5 * 0.2 / 100.0)  # g (sigma - p)/M
    cap = 1.0 * 2.0 * 10 * 1e-3 / 5.0
    assert baro.strain(-1e6, 5.0, 1e-3) == pytest.approx(-cap)  # the boundary at most limit * speed fast
    for bad in (dict(gain=1.0), dict(gain=0.0), dict(every=0), dict(limit=0.0)):
        with pytest.raises(ValueError):
            Barostat(1.0, 100.0, 2.0, **bad)
