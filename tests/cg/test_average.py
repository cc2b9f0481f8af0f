"""Time averages with block-average errors, sampling, and the Fields HDF5 form."""
import h5py
import numpy as np
import pytest

from micromacro import cg
from micromacro.io.atomic import atomic_h5
from tests.cg.snapshots import random_gas

POINTS = np.linspace(0.5, 7.5, 15)


def series(count=12, shifts=None):
    """Per-snapshot profiles of a random gas whose grains move a little and whose velocity shifts."""
    out = []
    rng = np.random.default_rng(4)
    for k in range(count):
        snap = random_gas(seed=20, periodic=(True, False))
        snap.x[:, 1] = np.clip(snap.x[:, 1] + 0.05 * rng.normal(size=snap.n), 0.0, 8.0)
        if shifts is not None:
            snap.v = snap.v + shifts[k]
        snap.t = 0.1 * k
        out.append(cg.profile(snap, POINTS, width=0.8))
    return out


def test_block_average_errors_and_mass_weighted_velocity():
    fields = series()
    avg = cg.time_average(fields, n_blocks=4)
    rho = np.array([f.data["density"] for f in fields])
    np.testing.assert_allclose(avg.data["density"], rho.mean(axis=0), rtol=1e-13)
    blocks = [rho[idx].mean(axis=0) for idx in np.array_split(np.arange(12), 4)]
    np.testing.assert_allclose(avg.errors["density"], np.std(blocks, axis=0, ddof=1) / 2.0, rtol=1e-12)
    j = np.array([f.data["momentum"] for f in fields]).mean(axis=0)
    np.testing.assert_allclose(avg.data["velocity"], j / rho.mean(axis=0)[:, None], rtol=1e-12)
    assert avg.attrs["n_snapshots"] == 12 and avg.attrs["n_blocks"] == 4
    assert avg.attrs["t_first"] == 0.0 and avg.attrs["t_last"] == pytest.approx(1.1)
    assert set(avg.errors) == set(avg.data)


def test_kinetic_stress_about_the_time_averaged_velocity():
    """Uniform velocity jumps between snapshots add rho * var(V) to the averaged kinetic stress."""
    shifts = np.zeros((6, 2))
    shifts[:, 0] = [0.0, 1.0, -1.0, 2.0, 0.5, -0.5]
    base = series(count=1)[0]
    fields = []
    for k in range(6):
        f = cg.Fields(geometry=base.geometry, grid=base.grid, kernel=base.kernel, width=base.width,
                      components=base.components, data={n: v.copy() for n, v in base.data.items()}, units={},
                      attrs=dict(base.attrs, t_first=float(k), t_last=float(k)))
        f.data["momentum"] = base.data["momentum"] + base.data["density"][:, None] * shifts[k]
        fields.append(cg.fields.complete(f))
    avg = cg.time_average(fields, n_blocks=3)
    extra = base.data["density"] * np.var(shifts[:, 0])
    np.testing.assert_allclose(avg.data["kinetic_stress"][:, 0, 0], base.data["kinetic_stress"][:, 0, 0] + extra,
                               rtol=1e-10)
    np.testing.assert_allclose(avg.data["kinetic_stress"][:, 1, 1], base.data["kinetic_stress"][:, 1, 1], rtol=1e-10)


def test_time_average_rejects_mixed_grids():
    a = series(count=2)
    b = cg.profile(random_gas(seed=20, periodic=(True, False)), POINTS[:-1], width=0.8)
    with pytest.raises(ValueError, match="differ"):
        cg.time_average(a + [b])
    with pytest.raises(ValueError, match="n_blocks"):
        cg.time_average(a, n_blocks=5)


def test_sample_interpolates_linearly():
    f = series(count=1)[0]
    x = np.column_stack((np.zeros(3), [POINTS[2], 0.5 * (POINTS[3] + POINTS[4]), 100.0]))
    rho = cg.sample(f, "density", x)
    d = f.data["density"]
    np.testing.assert_allclose(rho, [d[2], 0.5 * (d[3] + d[4]), d[-1]], rtol=1e-13)
    with pytest.raises(ValueError, match="no field"):
        cg.sample(f, "pressure", x)


def _equal(a, b):
    assert a.geometry == b.geometry and a.kernel == b.kernel and a.width == b.width
    assert a.components == b.components and a.units == b.units
    for d1, d2 in ((a.grid, b.grid), (a.data, b.data), (a.errors, b.errors)):
        assert list(d1) == list(d2)
        for name in d1:
            np.testing.assert_array_equal(d1[name], d2[name])
    for key, value in a.attrs.items():
        np.testing.assert_array_equal(b.attrs[key], value)


def test_h5_round_trip_and_identical_bytes(tmp_path):
    avg = cg.time_average(series(count=4), n_blocks=2)
    cell = cg.cell(random_gas(seed=1))
    paths = [tmp_path / "a.h5", tmp_path / "b.h5"]
    for path in paths:
        with atomic_h5(path) as h5:
            cg.fields_to_h5(h5.create_group("profile"), avg)
            cg.fields_to_h5(h5.create_group("cell"), cell)
    assert paths[0].read_bytes() == paths[1].read_bytes()
    with h5py.File(paths[0], "r") as h5:
        _equal(avg, cg.fields_from_h5(h5["profile"]))
        _equal(cell, cg.fields_from_h5(h5["cell"]))
        assert h5["profile/data/contact_stress"].attrs["units"] == "Pa"
        assert h5["profile/grid/y"].attrs["units"] == "m"
        assert h5["profile"].attrs["kernel"] == "gaussian" and h5["profile"].attrs["width"] == 0.8


def test_h5_rejects_foreign_group(tmp_path):
    with h5py.File(tmp_path / "x.h5", "w") as h5:
        with pytest.raises(ValueError, match="schema"):
            cg.fields_from_h5(h5.create_group("nothing"))
