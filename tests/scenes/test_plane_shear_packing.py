"""Packing generation (micromacro.packing): size laws, non-overlapping placement, walls, compression."""
import numpy as np
import pytest

from micromacro import packing
from micromacro.dem import ContactModel


def _min_gap(x, diameters, group, width):
    """Smallest surface distance over all pairs not glued to the same wall (minimum image in x)."""
    dx = x[:, None, :] - x[None, :, :]
    dx[..., 0] -= width * np.round(dx[..., 0] / width)
    dist = np.hypot(dx[..., 0], dx[..., 1]) - 0.5 * (diameters[:, None] + diameters[None, :])
    same_wall = (group[:, None] == group[None, :]) & (group[:, None] >= 0)
    return dist[np.triu_indices(len(x), 1)][~same_wall[np.triu_indices(len(x), 1)]].min()


@pytest.mark.parametrize("law", [packing.SizeLaw.polydisperse(1e-3, 0.2), packing.SizeLaw.uniform_area(1e-3)])
def test_size_law_moments_match_samples(law):
    d = law.draw(np.random.default_rng(1), 200_000)
    assert law.lo <= d.min() and d.max() <= law.hi
    assert np.mean(d) == pytest.approx(law.mean_diameter(), rel=2e-3)
    assert np.mean(np.pi * d**2 / 4) == pytest.approx(law.mean_area(), rel=2e-3)
    if law.kind == "area":  # areas uniform: flat histogram of D^2
        counts, _ = np.histogram(d**2, bins=10, range=(law.lo**2, law.hi**2))
        assert counts.std() / counts.mean() < 0.03


def test_size_law_rejects_bad_input():
    with pytest.raises(ValueError, match="size law"):
        packing.SizeLaw("volume", 1.0, 2.0)
    with pytest.raises(ValueError, match="lo <= hi"):
        packing.SizeLaw("diameter", 2.0, 1.0)


@pytest.mark.parametrize("wall", ["row", "layer"])
def test_loose_cell_has_no_overlap_and_layers_in_order(wall):
    rng = np.random.default_rng(3)
    law = packing.SizeLaw.uniform_area(1e-3) if wall == "layer" else packing.SizeLaw.polydisperse(1e-3, 0.2)
    kind = packing.GluedLayer(law, 3e-3) if wall == "layer" else packing.BondedRow(1e-3)
    width = 20e-3
    state = packing.loose_cell(rng, law.draw(rng, 150), width, kind, kind, rotation=wall == "row")
    assert _min_gap(state.x, 2 * state.radius, state.group, width) > 0
    y = state.x[:, 1]
    free, bottom, top = state.group < 0, state.group == packing.BOTTOM, state.group == packing.TOP
    assert free.sum() == 150 and y[bottom].max() < y[free].min() and y[free].max() < y[top].min()
    assert state.omega.shape == (len(y), 1 if wall == "row" else 0)
    if wall == "layer":  # a glued layer is at least 3 d thick, of the flow's sizes
        band = (y + state.radius)[bottom].max() - (y - state.radius)[bottom].min()
        assert band >= 3e-3 * 0.9 and state.radius[bottom].max() * 2 <= law.hi
    else:
        assert np.allclose(2 * state.radius[bottom], 1e-3) and bottom.sum() == 20


def test_bonded_row_needs_whole_diameters():
    with pytest.raises(ValueError, match="whole diameters"):
        packing.BondedRow(1e-3).build(None, 10.5e-3, 0.0)


def test_solid_fraction_of_a_known_column():
    """One disk between two wall disks H apart in a cell of width d: φ = (πd²/4)/(d H − πd²/4)."""
    from micromacro.io.snapshot import Snapshot

    d, h = 1.0, 2.0
    x = np.array([[0.5, 1.0], [0.5, 0.0], [0.5, h]])
    state = Snapshot(t=0.0, x=x, v=np.zeros_like(x), omega=np.zeros((3, 1)), radius=np.full(3, d / 2), mass=None,
                     group=np.array([-1, 0, 1], np.int32), contacts=None, box_lo=np.array([0.0, -1.0]),
                     box_hi=np.array([1.0, 4.0]), periodic=np.array([True, False]))
    area = np.pi * d**2 / 4
    assert packing.solid_fraction(state) == pytest.approx(area / (d * h - area))
    assert packing.wall_gap(state) == pytest.approx(h)


@pytest.mark.parametrize("mu", [0.0, 0.4])
def test_compression_reaches_the_load_and_relaxes(mu):
    """A small cell is compressed to P; the frictionless one has no rotational DOF and no phase 3."""
    rng = np.random.default_rng(5)
    d, width, pressure, density = 1e-3, 10e-3, 50.0, 2210.0
    law = packing.SizeLaw.polydisperse(d, 0.2)
    state = packing.loose_cell(rng, law.draw(rng, 60), width, packing.BondedRow(d), packing.BondedRow(d),
                               rotation=mu > 0)
    model = ContactModel(kn=1e3 * pressure, kt_ratio=0.5, restitution=0.1, mu=mu,
                         tangential="coulomb_history" if mu > 0 else "none")
    sim, stats = packing.compress(state, density, model, packing.Compression(pressure=pressure, max_time=0.3),
                                  n_c=25, skin=0.2 * d, max_overlap=0.1)
    assert stats["compressed"] and stats["settled"] and stats["relaxed"] is (True if mu > 0 else None)
    snap = sim.snapshot()
    assert snap.omega.shape[1] == (1 if mu > 0 else 0)
    force = sim.measure()["wall_force"][packing.TOP][1]
    assert force == pytest.approx(pressure * width, rel=0.05)
    assert 0.75 < packing.solid_fraction(snap) < 0.9
