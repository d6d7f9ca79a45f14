"""Ablations and sweeps from Python: the command line's numbers byte for byte, progress shown."""

import filecmp
import json

import mmbench
from conftest import LOW, SOURCE, cli, fresh_python

ARGS = dict(controllers=["C1", "C4"], seeds=2, jobs=2, overrides=["duration=0.3"])


def test_the_summary_is_that_of_the_command_line(mmbench_binary, tmp_path):
    code, err = cli(mmbench_binary, "ablation", LOW, "--controllers", "C1,C4", "--seeds", 2,
                    "--jobs", 2, "--set", "duration=0.3", "--out", tmp_path / "cli")
    assert code == 0, err
    fresh_python(f"import mmbench\nmmbench.ablation([{LOW!r}], out={str(tmp_path / 'py')!r}, "
                 f"**{ARGS!r})\n")
    for name in ("summary.json", "table.md", "table.csv", "paired.csv"):
        assert filecmp.cmp(tmp_path / "cli" / name, tmp_path / "py" / name, shallow=False), name


def test_a_python_controller_is_ranked_beside_c1_to_c4(tmp_path, capfd):
    import controllers
    controllers.register()
    summary = mmbench.ablation([LOW], controllers=["C1", "C2", "C3", "C4", "py_task_pd"], seeds=1,
                               jobs=2, out=tmp_path / "a", overrides={"duration": 1})
    assert "runs" in capfd.readouterr().err  # the progress line
    assert summary["controllers"] == ["C4", "C3", "C2", "C1", "py_task_pd"]
    py = [r for r in summary["runs"] if r["controller"] == "py_task_pd"]
    assert len(py) == 1 and py[0]["metrics"]["status"]["state"] == "ok"
    assert "| py_task_pd |" in (tmp_path / "a/table.md").read_text()


def test_a_sweep_and_its_summary(mmbench_binary, tmp_path):
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(f"name: py\nscenario: {LOW}\ncontrollers: [C1]\nseeds: 1\n"
                     "set: [duration=0.3]\naxes:\n  - {key: wall.stiffness, values: [1000, 5000]}\n")
    report = mmbench.sweep(sweep, tmp_path / "py", jobs=2)
    assert (report["total"], report["ran"], report["failed"]) == (2, 2, 0)
    assert isinstance(report["summary"], dict)
    code, err = cli(mmbench_binary, "sweep", sweep, "--out", tmp_path / "cli", "--jobs", 2)
    assert code == 0, err
    assert filecmp.cmp(tmp_path / "cli/summary.csv", tmp_path / "py/summary.csv", shallow=False)
