"""Determinism: bitwise identical trajectories for any thread count at a fixed number of work chunks;
checkpoint/resume is exact."""
import os
import subprocess
import sys

import numpy as np
import pytest

from micromacro.dem import Box, ContactModel, Particles, RigidWall, Simulation

SCRIPT = r'''
import hashlib, sys
import numpy as np
from micromacro.dem import Box, ContactModel, Particles, Simulation
d = np.load(sys.argv[1])
out = []
for dim in (2, 3):
    x, r, L = d[f"x{dim}"], d[f"r{dim}"], d[f"L{dim}"]
    v = np.random.default_rng(0).normal(0, 1, x.shape)
    chunks = None if sys.argv[2] == "default" else int(sys.argv[2])
    sim = Simulation(Particles.create(x, r, 1.0, v=v), Box(np.zeros(dim), L, (True,) * dim, le_rate=1.0),
                     ContactModel(1e4), max_overlap=0.5, chunks=chunks)
    assert sim.chunks == (2 if chunks is None else chunks)
    sim.parallel = True  # exercise the threaded path even for this small system
    sim.run(200, every=100)
    st = sim.get_state()
    h = hashlib.sha256()
    for k in sorted(st):
        h.update(np.ascontiguousarray(st[k]).tobytes() if isinstance(st[k], np.ndarray) else repr(st[k]).encode())
    out.append(h.hexdigest())
import numba
print(numba.get_num_threads(), " ".join(out))
'''


def test_bitwise_for_any_thread_count_at_fixed_chunks(tmp_path, packing2d, packing3d):
    """The default 2 chunks at 1 and 2 threads, and 4 chunks at 1 and 3 threads (a thread count that does
    not divide the chunks): each pair of trajectories is bitwise identical, and its checkpoint with it."""
    f = tmp_path / "pk.npz"
    np.savez(f, x2=packing2d[0], r2=packing2d[1], L2=packing2d[2], x3=packing3d[0], r3=packing3d[1], L3=packing3d[2])
    script = tmp_path / "run.py"
    script.write_text(SCRIPT)
    res = {}
    for chunks, nt in (("default", "1"), ("default", "2"), ("4", "1"), ("4", "3")):
        env = dict(os.environ, NUMBA_NUM_THREADS=nt)
        out = subprocess.run([sys.executable, str(script), str(f), chunks], env=env, capture_output=True, text=True,
                             timeout=300)
        assert out.returncode == 0, out.stderr
        threads, *hashes = out.stdout.split()
        assert threads == nt
        res.setdefault(chunks, []).append(hashes)
    assert res["default"][0] == res["default"][1]
    assert res["4"][0] == res["4"][1]


def _state_equal(a, b):
    assert a.keys() == b.keys()
    for k in a:
        if isinstance(a[k], np.ndarray):
            assert a[k].dtype == b[k].dtype and np.array_equal(a[k], b[k], equal_nan=True), k
        else:
            assert a[k] == b[k] or (a[k] != a[k] and b[k] != b[k]), k


def test_serial_and_threaded_paths_bitwise(packing2d):
    x, r, L = packing2d
    v = np.random.default_rng(2).normal(0, 1, x.shape)
    out = []
    for par in (False, True):
        sim = Simulation(Particles.create(x, r, 1.0, v=v), Box((0, 0), L, (True, True), le_rate=0.5),
                         ContactModel(1e4), max_overlap=0.5)
        sim.parallel = par
        sim.run(300, every=100)
        out.append(sim.get_state())
    _state_equal(*out)


@pytest.mark.parametrize("walls", [False, True])
def test_checkpoint_resume_bitwise(packing2d, walls):
    x, r, L = packing2d
    v = np.random.default_rng(1).normal(0, 1, x.shape)
    group = np.where(x[:, 1] < 1.0, 0, np.where(x[:, 1] > L[1] - 1.0, 1, -1)) if walls else None
    rigid = (RigidWall(0, (0.0, 0.0)), RigidWall(1, (1.0, 0.0), servo_axis=1, servo_force=-20.0 * L[0],
                                                  servo_damping=50.0)) if walls else ()
    box = Box((0, -1), (L[0], L[1] + 1), (True, False)) if walls else Box((0, 0), L, (True, True), le_rate=0.5)

    def make():
        return Simulation(Particles.create(x, r, 1.0, v=v, group=group), box, ContactModel(1e4), walls=rigid,
                          max_overlap=0.5)

    ref = make().run(600, every=600)
    sim = make().run(250, every=100)
    state = sim.get_state()
    resumed = Simulation.from_state({k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in state.items()})
    resumed.run(350, every=70)
    _state_equal(ref.get_state(), resumed.get_state())
    assert ref.step == resumed.step == 600


def test_work_chunks_come_from_the_run_and_survive_a_resume(packing2d):
    from micromacro.kernels import chunks_of_runs, work_chunks

    x, r, L = packing2d
    with chunks_of_runs(3):
        sim = Simulation(Particles.create(x, r, 1.0), Box((0, 0), L, (True, True), le_rate=0.5), ContactModel(1e4))
    assert sim.chunks == 3 and work_chunks() == 2  # the default outside
    sim.run(20)
    assert Simulation.from_state(sim.get_state()).chunks == 3
    with pytest.raises(ValueError, match="work chunks"):
        chunks_of_runs(0)
