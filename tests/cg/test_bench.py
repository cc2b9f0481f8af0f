"""The coarse-graining benchmark runs and ends with its contract line (timing is not asserted)."""
import re

import numpy as np

from micromacro.cg.bench import main, sheared_packing


def test_bench_prints_ms_per_snapshot_last(capsys):
    assert main(["--particles", "2000", "--repeats", "1", "--relax", "10"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert re.fullmatch(r"cg ms/snapshot: \d+\.\d+", lines[-1])
    assert any(line.startswith("evaluations/s: ") for line in lines)


def test_bench_packing_is_deterministic_and_dense():
    a, b = sheared_packing(n=2000, relax=10), sheared_packing(n=2000, relax=10)
    assert np.array_equal(a.x, b.x) and np.array_equal(a.contacts.force, b.contacts.force)
    free = a.group < 0
    z = (2 * np.sum(free[a.contacts.i] & free[a.contacts.j]) + np.sum(free[a.contacts.i] ^ free[a.contacts.j]))
    assert 2.5 < z / free.sum() < 4.5
