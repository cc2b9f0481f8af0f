"""``micromacro stages``: sums of Snakemake benchmark files and perf records per stage."""
import json

from micromacro.stages import collect, main

HEADER = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"


def test_collects_wall_cpu_and_particle_steps_per_stage(tmp_path, capsys):
    bench = tmp_path / "benchmarks" / "runs" / "scene"
    bench.mkdir(parents=True)
    for name, wall, cpu in (("v1", 10.0, 19.0), ("v2", 30.0, 55.0)):
        (bench / f"{name}.tsv").write_text(HEADER + f"{wall}\t0:00:10\t1\t1\t1\t1\t0\t0\t100\t{cpu}\n")
        runs = tmp_path / "runs" / "scene"
        runs.mkdir(parents=True, exist_ok=True)
        (runs / f"{name}.perf.json").write_text(json.dumps({"steps": 1000, "particles": 100, "wall_time_s": wall / 2}))
    table = collect(tmp_path)
    assert table["runs/scene"]["jobs"] == 2
    assert table["runs/scene"]["wall"] == 40.0 and table["runs/scene"]["cpu"] == 74.0
    assert table["runs/scene"]["particle_steps"] == 2e5 and table["runs/scene"]["sim_wall"] == 20.0
    assert main([str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "runs/scene" in out and "1e+04" in out


def test_refuses_a_folder_without_benchmarks(tmp_path, capsys):
    assert main([str(tmp_path)]) == 2
    assert "run the study first" in capsys.readouterr().err
