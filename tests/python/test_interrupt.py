"""Stopping work from Python: the first Ctrl-C stops a Python controller that hangs, and a run's
wall-clock limit (time_limit) stops a run, whatever its controller does."""

import json
import math
import signal
import subprocess
import sys
import time

import pytest

import mmbench
from conftest import SOURCE

HOLD = str(SOURCE / "scenarios/hold.yaml")

# a controller whose update never returns: `body` loops in the interpreter or sleeps in C
# (one write of the whole line: two threads' print() calls can interleave as "hanginghanging")
HANG = ("import sys, time, mmbench\n"
        "class Hang(mmbench.Controller):\n"
        "    def update(self, state, reference, model):\n"
        "        sys.stdout.write('hanging\\n')\n"
        "        sys.stdout.flush()\n"
        "        {body}\n"
        "mmbench.register_controller('hang', Hang)\n")


@pytest.mark.parametrize("call, body", [
    ("mmbench.run({hold!r}, controller='hang')", "while True: pass"),
    ("mmbench.run({hold!r}, controller='hang')", "time.sleep(1e9)"),
    ("mmbench.ablation([{hold!r}], controllers=['hang'], seeds=3, jobs=1, out={out!r})",
     "while True: pass"),
    ("mmbench.ablation([{hold!r}], controllers=['hang'], seeds=4, jobs=2, out={out!r})",
     "while True: time.sleep(0.01)"),
], ids=["run_loop", "run_sleep", "ablation_loop", "ablation_two_threads_polling"])
def test_the_first_ctrl_c_stops_a_python_controller_that_hangs(tmp_path, call, body):
    # Python gets KeyboardInterrupt and goes on: a second run is fine; the ablation's folder
    # does not appear, its staging stays to resume
    out = str(tmp_path / "a")
    code = (HANG.format(body=body) + "try:\n    " + call.format(hold=HOLD, out=out) + "\n"
            "except KeyboardInterrupt:\n    print('KeyboardInterrupt', flush=True)\n"
            f"r = mmbench.run({HOLD!r}, overrides={{'duration': 0.05}})\n"
            "print('then', r.status['state'])\n")
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline() == "hanging\n"
    time.sleep(0.5)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    try:
        output, _ = p.communicate(timeout=30)
    finally:
        p.kill()
    assert p.returncode == 0, output
    assert "KeyboardInterrupt\nthen ok\n" in output, output
    assert time.monotonic() - sent < 10
    assert not (tmp_path / "a").exists()


def test_a_time_limit_fails_a_run_naming_the_limit():
    r = mmbench.run(HOLD, overrides={"duration": 3600}, time_limit=0.5)
    assert r.status["state"] == "failed"
    assert r.status["reason"].startswith("wall-clock limit of 0.5 s reached at t = ")
    t = float(r.status["reason"].split("t = ")[1].split()[0])
    assert 0 < t < 3600 and t == pytest.approx(r.status["time"], abs=1e-6)
    assert r.metrics["status"]["time_limit"] == 0.5


def test_a_time_limit_not_reached_changes_no_number():
    a = mmbench.run(HOLD, overrides={"duration": 0.5})
    b = mmbench.run(HOLD, overrides={"duration": 0.5}, time_limit=1000)
    a.metrics.pop("timing"), b.metrics.pop("timing")
    assert a.metrics == b.metrics and a.status == b.status
    assert (a.array == b.array).all()


def test_a_time_limit_stops_a_python_controller_that_hangs(tmp_path):
    # in run() on the interpreter's main thread, in an ablation on the batch's threads
    out = str(tmp_path / "a")
    code = HANG.format(body="while True: pass") + (
        f"r = mmbench.run({HOLD!r}, controller='hang', time_limit=0.5)\n"
        "print(r.status['reason'])\n"
        f"mmbench.ablation([{HOLD!r}], controllers=['hang'], seeds=2, jobs=2, out={out!r}, "
        "time_limit=0.5)\n")
    started = time.monotonic()
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert time.monotonic() - started < 30
    assert "\nwall-clock limit of 0.5 s reached at t = 0 s\n" in r.stdout, r.stdout
    for seed in (1, 2):
        status = json.loads((tmp_path / f"a/runs/hold/hang/seed_{seed}/metrics.json")
                            .read_text())["status"]
        assert status["state"] == "failed" and status["time_limit"] == 0.5
        assert status["reason"] == "wall-clock limit of 0.5 s reached at t = 0 s"


def test_a_sweep_resumed_runs_again_what_a_time_limit_stopped(tmp_path):
    sweep = tmp_path / "s.yaml"
    sweep.write_text(f"name: s\nscenario: {HOLD}\ncontrollers: [joint_pd]\nseeds: 2\n"
                     "set: [duration=2]\naxes:\n  - {key: wall.stiffness, values: [1000, 2000]}\n")
    out = tmp_path / "o"
    first = mmbench.sweep(sweep, out, jobs=1, time_limit=0.001)
    assert (first["total"], first["ran"], first["failed"]) == (4, 4, 4)
    again = mmbench.sweep(sweep, out, jobs=1)
    assert (again["total"], again["skipped"], again["ran"], again["failed"]) == (4, 0, 4, 0)
    again = mmbench.sweep(sweep, out, jobs=1)
    assert (again["skipped"], again["ran"]) == (4, 0)


@pytest.mark.parametrize("limit", [math.nan, math.inf, -1.0, 0.0])
def test_a_bad_time_limit_is_refused_naming_it(tmp_path, limit):
    with pytest.raises(mmbench.InputError, match="time_limit: must be a number of seconds"):
        mmbench.run(HOLD, time_limit=limit)
    with pytest.raises(mmbench.InputError, match="time_limit"):
        mmbench.ablation([HOLD], controllers=["joint_pd"], seeds=1, out=tmp_path / "a",
                         time_limit=limit)
    assert not list(tmp_path.iterdir())
