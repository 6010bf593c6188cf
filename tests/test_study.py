"""Monte Carlo studies (python/aerialarm/study): the draws, Dask against serial execution, a
worker killed mid-study, resuming, the summary and the command line.

The study scenario is tests/data/study_short.toml: a 3 s Case-R grasp (about 0.15 s a run)
with one design that is stable for every draw and one that diverges for every draw.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from aerialarm.master import model_parameters, table_one
from aerialarm.runner import identify_period
from aerialarm.scenario import Deviations, deviated, find
from aerialarm.study import (Bounds, apply_draw, build_tasks, draw, local_cluster, run_study,
                             run_task, summarize)
from aerialarm.study import cli
from aerialarm.study.draws import OFFSETS, RELATIVE, table_two
from aerialarm.study.staging import CACHE_ENV, read_fmu
from aerialarm.study.store import RunStore, StudyMismatch, read_rows
from aerialarm.study.summary import wilson

SHORT = Path(__file__).parent / "data" / "study_short.toml"
N = 6
#: Metrics that depend on the machine's speed, not on the run.
TIMING = {"wall_time_s"}


def same(a, b) -> bool:
    return a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a)
                      and math.isnan(b))


def identical(a: list[dict], b: list[dict]) -> bool:
    """Rows equal in every column, timing included (NaN equal to NaN)."""
    return len(a) == len(b) and all(list(x) == list(y) and all(same(x[k], y[k]) for k in x)
                                    for x, y in zip(a, b))


def assert_same_rows(got: list[dict], expected: list[dict]) -> None:
    """Bit-equal apart from timing: a run is deterministic given its index, whichever
    process runs it."""
    by_key = {(r["index"], r["variant"]): r for r in got}
    assert len(by_key) == len(got) == len(expected)
    for want in expected:
        row = by_key[want["index"], want["variant"]]
        assert list(row) == list(want)
        for k in want:
            if k not in TIMING:
                assert same(row[k], want[k]), (want["index"], want["variant"], k)


@pytest.fixture(scope="module")
def scenario():
    return find(SHORT)


@pytest.fixture(scope="module")
def serial_rows(scenario, plant_fmu, controller_fmu):
    """The study's runs, each computed in this process: the reference for Dask."""
    tasks = build_tasks(scenario, range(8), 1, plant_fmu=plant_fmu)
    return [run_task(t, plant_fmu, controller_fmu) for t in tasks]


@pytest.fixture(scope="module")
def worker_cache(tmp_path_factory):
    return tmp_path_factory.mktemp("worker_fmus")


@pytest.fixture(scope="module")
def client(worker_cache):
    """Two single-threaded worker processes over loopback, whose FMU cache is a directory
    no other process writes: whatever FMU they use came to them through the study."""
    from distributed import Client

    with local_cluster(2, env={CACHE_ENV: str(worker_cache)}) as cluster, \
            Client(cluster) as c:
        yield c


# ---------------------------------------------------------------------------------- draws


def test_draws_are_reproducible_and_independent_of_the_number_of_runs(scenario, plant_fmu):
    assert draw(1, 7) == draw(1, 7)
    assert draw(1, 7) != draw(1, 8)
    assert draw(1, 7) != draw(2, 7)
    few = build_tasks(scenario, range(3), 5, plant_fmu=plant_fmu)
    one = build_tasks(scenario, [2], 5, plant_fmu=plant_fmu)
    assert [t.draw for t in few if t.index == 2] == [t.draw for t in one]
    assert few[-1].spec.plant == one[-1].spec.plant


def test_each_parameter_is_drawn_independently_within_its_bound():
    bounds = Bounds()
    draws = [draw(3, i, bounds) for i in range(500)]
    rel = np.array([[d.relative[k] for k in RELATIVE] for d in draws])
    off = np.array([[d.offsets[k] for k in OFFSETS] for d in draws])
    limits = np.array([bounds.relative(k) for k in RELATIVE])
    assert np.all(np.abs(rel) <= limits)
    assert np.all((off >= 0.0) & (off <= 0.01))
    # Uniform: with 500 draws each extreme decile is hit (miss probability 0.9^500).
    assert np.all(rel.min(axis=0) < -0.9 * limits) and np.all(rel.max(axis=0) > 0.9 * limits)
    assert np.all(off.min(axis=0) < 0.001) and np.all(off.max(axis=0) > 0.009)
    # Independent: the sample correlation of independent draws has a standard deviation of
    # 1/sqrt(500) = 0.045; 0.2 is over 4 of them, while one factor per group would give 1.
    corr = np.corrcoef(np.hstack([rel, off]).T)
    assert np.max(np.abs(corr - np.eye(corr.shape[0]))) < 0.2
    seeds = [d.noise_seed for d in draws]
    assert len(set(seeds)) == len(seeds) and all(0 <= s < 2**31 for s in seeds)


def test_bounds_read_from_table_two():
    assert Bounds.from_deviations(Deviations()) == Bounds()
    wide = Bounds.from_deviations(Deviations(masses=-0.03, d2=(0.0, 0.02), dG=(-0.01, 0.0)))
    assert wide.masses == 0.03 and wide.d2 == (0.0, 0.02) and wide.dG == (-0.01, 0.0)


@pytest.mark.parametrize("elastic", [False, True])
def test_apply_draw_mirrors_the_runners_deviation(plant_fmu, elastic):
    believed = table_one(plant_fmu)
    dev = Deviations()
    assert apply_draw(believed, table_two(dev), elastic) == deviated(believed, dev, elastic)


def test_only_the_actual_plant_is_drawn(scenario, plant_fmu):
    nominal = table_one(plant_fmu)
    for task in build_tasks(scenario, [4], 1, plant_fmu=plant_fmu):
        variant = next(v for v in scenario.variants if v.label == task.variant)
        believed, _ = model_parameters(scenario, variant, nominal)
        real = apply_draw(believed, task.draw, scenario.elastic)
        assert task.spec.kind == "actual"
        assert {k: task.spec.plant[k] for k in real} == real
        assert task.spec.plant["noise_seed"] == task.draw.noise_seed
        assert task.spec.plant["noise_enabled"] and task.spec.plant["sampling_enabled"]
        # The controller keeps Table I: it is not told the draw.
        assert {k: task.spec.controller[k] for k in believed} == believed


def test_an_identified_period_is_identified_on_the_drawn_plant(plant_fmu, controller_fmu):
    base = find(SHORT)
    short = dataclasses.replace(base, elastic=True, trajectory=2, grasp=None, duration=0.3,
                                split_time=0.1, identify_period=True,
                                controller={**base.controller, "osc_period": "identified"})
    task = build_tasks(short, [0], 1, plant_fmu=plant_fmu)[0]
    row = run_task(task, plant_fmu, controller_fmu)
    assert row["osc_period"] == identify_period(plant_fmu, task.identify)
    # ±10 % inertia and ±5 % stiffness move the 0.255 s period by at most about ±8 %.
    assert abs(row["osc_period"] - 0.255) < 0.02
    grasp = run_task(build_tasks(find(SHORT), [0], 1, plant_fmu=plant_fmu)[0], plant_fmu,
                     controller_fmu)
    assert math.isnan(grasp["osc_period"])


# ---------------------------------------------------------------------------------- Dask


def test_dask_study_equals_the_serial_runs(client, scenario, serial_rows, plant_fmu,
                                           controller_fmu, worker_cache, tmp_path):
    outcome = run_study(scenario, N, seed=1, out=tmp_path, client=client,
                        plant_fmu=plant_fmu, controller_fmu=controller_fmu, progress=False)
    expected = [r for r in serial_rows if r["index"] < N]
    assert_same_rows(outcome.rows, expected)
    assert_same_rows(read_rows(tmp_path / "study_short" / "runs.csv"), expected)
    assert outcome.workers == 2 and len(outcome.executed) == 2 * N and not outcome.failed
    # A diverging run is an outcome: stored, counted, not a failure.
    summary = summarize(outcome.rows)
    assert summary["k.m."]["stable"] == N
    assert summary["fast poles"]["stable"] == 0 and summary["fast poles"]["runs"] == N
    for variant, s in summary.items():
        mine = [r for r in outcome.rows if r["variant"] == variant]
        assert s["success"] == sum(r["success"] for r in mine)
        assert all(r["success"] == (r["verdict"] == "stable" and r["within_limits"])
                   for r in mine)
    for name in ("summary.md", "summary.json", "boxplots.png", "study.json"):
        assert (tmp_path / "study_short" / name).exists()
    # The workers ran the FMUs they were sent, staged by content hash in their own cache.
    for fmu in (plant_fmu, controller_fmu):
        ref, data = read_fmu(fmu)
        assert (worker_cache / ref.digest / ref.name).read_bytes() == data


def test_interrupted_study_resumes_without_repeating_finished_runs(client, scenario,
                                                                    serial_rows, tmp_path):
    def interrupt_after_four(_row, seen=[]):
        seen.append(_row)
        if len(seen) == 4:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_study(scenario, N, seed=1, out=tmp_path, client=client, progress=False,
                  on_result=interrupt_after_four, write_report=False)
    runs = tmp_path / "study_short" / "runs.csv"
    first = read_rows(runs)
    assert len(first) == 4
    finished = {(r["index"], r["variant"]) for r in first}

    outcome = run_study(scenario, N, seed=1, out=tmp_path, client=client, progress=False)
    assert outcome.skipped == 4
    assert len(outcome.executed) == 2 * N - 4
    assert not finished & set(outcome.executed)
    rows = read_rows(runs)
    # The finished runs are the very rows written before: their wall times are unchanged,
    # which a repeated run would not reproduce.
    assert identical(rows[:4], first)
    assert_same_rows(rows, [r for r in serial_rows if r["index"] < N])

    again = run_study(scenario, N, seed=1, out=tmp_path, client=client, progress=False)
    assert again.executed == [] and again.skipped == 2 * N
    assert identical(read_rows(runs), rows)


def test_a_worker_killed_mid_study_loses_nothing(scenario, serial_rows, plant_fmu,
                                                 controller_fmu, tmp_path):
    from distributed import Client

    n = 8
    killed = {}
    with local_cluster(2) as cluster, Client(cluster) as c:
        def kill_a_busy_worker(_row):
            if killed:
                return
            busy = [w for w, keys in c.processing().items() if keys]
            if not busy:
                return  # between tasks: try again at the next result
            pids = c.run(os.getpid, workers=busy[:1])
            (address, pid), = pids.items()
            os.kill(pid, signal.SIGKILL)
            killed[address] = pid

        outcome = run_study(scenario, n, seed=1, out=tmp_path, client=c, progress=False,
                            plant_fmu=plant_fmu, controller_fmu=controller_fmu,
                            on_result=kill_a_busy_worker)
        assert killed, "no worker was busy to be killed"
        # The victim is gone for good (its nanny starts a new process in its place).
        assert not set(killed.values()) & set(c.run(os.getpid).values())
    assert not outcome.failed
    rows = read_rows(tmp_path / "study_short" / "runs.csv")
    keys = [(r["index"], r["variant"]) for r in rows]
    assert sorted(keys) == sorted({(i, v) for i in range(n) for v in ("k.m.", "fast poles")})
    assert_same_rows(rows, serial_rows)


@pytest.fixture
def external_scheduler(tmp_path):
    """An existing cluster as a user starts one: `dask scheduler` and one `dask worker`,
    separate processes over loopback, whose Python path lacks this repository (so the
    worker has only the requirements installed) and whose FMU cache is its own."""
    from distributed import Client

    dask = Path(sys.executable).with_name("dask")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    address_file = tmp_path / "scheduler.json"
    common = dict(cwd=tmp_path, env=env, stdout=subprocess.DEVNULL,
                  stderr=subprocess.DEVNULL)
    processes = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", "0",
                                   "--no-dashboard", "--scheduler-file", address_file],
                                  **common)]
    try:
        # `python -c`, without a nanny (whose worker process would re-read site-packages):
        # the venv may hold an editable install of this package, which the worker must not
        # see.
        hide = (f"import sys; sys.path[:] = [p for p in sys.path "
                f"if not p.startswith({str(Path(__file__).parents[1] / 'python')!r})]; "
                "from distributed.cli.dask_worker import main; main()")
        processes.append(subprocess.Popen(
            [sys.executable, "-c", hide, "--scheduler-file", address_file, "--nthreads", "1",
             "--no-nanny", "--no-dashboard"],
            **{**common, "env": {**env, CACHE_ENV: str(tmp_path / "worker_cache")}}))
        with Client(scheduler_file=str(address_file), timeout=60) as c:
            c.wait_for_workers(1, timeout=60)
            address = c.scheduler.address
        yield address
    finally:
        for process in reversed(processes):
            process.terminate()
            try:
                process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                process.kill()


def test_an_existing_cluster_gets_the_fmus_and_the_code(external_scheduler, scenario,
                                                        serial_rows, plant_fmu, tmp_path):
    with pytest.raises(RuntimeError, match="cannot import the aerialarm package"):
        run_study(scenario, 2, seed=1, out=tmp_path, scheduler=external_scheduler,
                  progress=False)
    assert cli.main([str(SHORT), "-n", "2", "--scheduler", external_scheduler,
                     "--upload-code", "--out", str(tmp_path)]) == 0
    rows = read_rows(tmp_path / "study_short" / "runs.csv")
    assert_same_rows(rows, [r for r in serial_rows if r["index"] < 2])
    ref, data = read_fmu(plant_fmu)
    assert (tmp_path / "worker_cache" / ref.digest / ref.name).read_bytes() == data


# ------------------------------------------------------------------------ store, summary


def test_store_drops_a_partial_last_line_and_refuses_another_study(tmp_path):
    identity = {"scenario": "x", "base_seed": 1}
    row = {"index": 0, "variant": "a", "verdict": "stable", "success": True, "x": 0.1}
    with RunStore(tmp_path, identity) as store:
        assert store.append(row) and not store.append(row)
    with (tmp_path / "runs.csv").open("a") as f:
        f.write("1,a,unsta")  # killed mid-write
    with RunStore(tmp_path, identity) as reopened:
        assert reopened.done == {(0, "a")}
        assert reopened.append({**row, "index": 1, "verdict": "unstable:\nat t = 1 s"})
    rows = read_rows(tmp_path / "runs.csv")
    assert [r["index"] for r in rows] == [0, 1] and rows[1]["verdict"] == "unstable: at t = 1 s"
    with pytest.raises(StudyMismatch, match="base_seed"):
        RunStore(tmp_path, {**identity, "base_seed": 2})
    with RunStore(tmp_path, {**identity, "base_seed": 2}, fresh=True) as fresh:
        assert fresh.done == set()


def test_a_study_of_another_seed_is_not_mixed_in(scenario, tmp_path):
    run_study(scenario, 0, seed=1, out=tmp_path, workers=0, progress=False)
    with pytest.raises(StudyMismatch):
        run_study(scenario, 0, seed=2, out=tmp_path, workers=0, progress=False)
    edited = dataclasses.replace(scenario, duration=2.9)
    with pytest.raises(StudyMismatch, match="scenario_digest"):
        run_study(edited, 0, seed=1, out=tmp_path, workers=0, progress=False)


def test_summary_rates_and_percentiles():
    def row(i, verdict, success, value):
        return {"index": i, "variant": "a", "verdict": verdict, "success": success,
                "fraction_at_limit": 0.0, **{c: value for c in
                ("x1_peak_error_after", "z1_peak_error_after", "theta12_peak_error_after",
                 "x1_rms_error_after", "z1_rms_error_after", "theta12_rms_error_after",
                 "u_t_peak", "u_r_peak", "tau_peak", "velocity_ratio")}}
    rows = [row(i, "stable", i % 2 == 0, float(i + 1)) for i in range(20)]
    rows += [row(20 + i, "unstable: diverged", False, 1e6) for i in range(5)]
    s = summarize(rows)["a"]
    assert (s["runs"], s["stable"], s["success"]) == (25, 20, 10)
    assert s["indices_complete"]
    m = s["metrics"]["x1_peak_error_after"]
    # numpy's linear percentiles of 1..20: the diverged runs' 1e6 is left out.
    assert [m["p5"], m["p50"], m["p95"], m["max"]] == pytest.approx([1.95, 10.5, 19.05, 20.0])
    assert m["n"] == 20
    low, high = wilson(0, 10)
    # The Wilson interval of 0/10 is [0, 0.2775] (z = 1.96).
    assert low == 0.0 and high == pytest.approx(0.2775, abs=1e-4)


# ---------------------------------------------------------------------------- commands


def test_commands_run_summary_compare(tmp_path, capsys):
    out = tmp_path / "studies"
    assert cli.main([str(SHORT), "-n", "2", "--workers", "0", "--out", str(out)]) == 0
    assert cli.main(["run", str(SHORT), "-n", "3", "--workers", "0", "--out", str(out),
                     "--variant", "k.m."]) == 0
    rows = read_rows(out / "study_short" / "runs.csv")
    assert len(rows) == 5  # 2 draws x 2 variants, then draw 2 of k.m. only
    assert cli.main(["summary", str(out / "study_short")]) == 0
    assert cli.main(["compare", str(out / "study_short"), "--out",
                     str(tmp_path / "cmp.png")]) == 0
    assert (tmp_path / "cmp.png").stat().st_size > 0
    table = (tmp_path / "cmp.md").read_text()
    assert "| study_short | k.m. | 3 |" in table and "| study_short | fast poles | 2 |" in table
    assert cli.main(["no_such_scenario", "-n", "1", "--workers", "0"]) == 2
    assert cli.main([str(SHORT), "-n", "1", "--seed", "9", "--workers", "0",
                     "--out", str(out)]) == 2
    assert "another study" in capsys.readouterr().err


# ------------------------------------------------------- one writer, one identity, sound rows


def test_a_second_writer_is_refused_while_the_first_holds_the_study(scenario, tmp_path,
                                                                    capsys):
    directory = tmp_path / "study_short"
    holder = subprocess.Popen(
        [sys.executable, "-c", "import sys, time; sys.path.insert(0, sys.argv[1]); "
         "from aerialarm.study.store import RunStore; s = RunStore(sys.argv[2], {}); "
         "print('locked', flush=True); time.sleep(60)",
         str(Path(__file__).parents[1] / "python"), str(directory)],
        stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        assert cli.main([str(SHORT), "-n", "1", "--workers", "0", "--out", str(tmp_path)]) == 2
        err = capsys.readouterr().err
        assert f"is being written by another study (process {holder.pid})" in err
        assert not (directory / "runs.csv").exists()
    finally:
        holder.kill()
        holder.wait()
    # The lock goes with its holder, even one killed (--fresh: the holder's study.json is
    # not this study's).
    assert cli.main([str(SHORT), "-n", "1", "--workers", "0", "--fresh",
                     "--out", str(tmp_path)]) == 0
    with RunStore(tmp_path / "x", {}):
        with pytest.raises(StudyMismatch, match="being written by another study"):
            RunStore(tmp_path / "x", {})


@pytest.fixture
def stored(scenario, plant_fmu, controller_fmu, tmp_path):
    """A finished 2-draw study in tmp_path (serial), and its runs.csv."""
    run_study(scenario, 2, seed=1, out=tmp_path, workers=0, progress=False,
              write_report=False)
    return tmp_path / "study_short" / "runs.csv"


def test_resume_checks_the_identity_even_without_study_json(scenario, stored, tmp_path,
                                                            monkeypatch):
    manifest = stored.with_name("study.json")
    recorded = json.loads(manifest.read_text())
    assert {"scenario_digest", "base_seed", "plant_fmu", "controller_fmu", "code"} <= set(
        recorded)
    # Another seed, after study.json was removed: refused, not mixed in.
    manifest.unlink()
    with pytest.raises(StudyMismatch, match="study.json is missing"):
        run_study(scenario, 2, seed=2, out=tmp_path, workers=0, progress=False)
    # study.json edited to claim the other seed: the rows' draws give them away.
    manifest.write_text(json.dumps({**recorded, "base_seed": 2}))
    with pytest.raises(StudyMismatch, match=r"runs.csv:2: run 0 has noise_seed"):
        run_study(scenario, 2, seed=2, out=tmp_path, workers=0, progress=False)
    manifest.write_text(json.dumps(recorded))
    # Other code or another controller FMU: another study.
    from aerialarm.study import identity as identity_module
    monkeypatch.setattr(identity_module, "code_digest", lambda: "0" * 64)
    with pytest.raises(StudyMismatch, match="differs in code"):
        run_study(scenario, 2, seed=1, out=tmp_path, workers=0, progress=False)
    monkeypatch.undo()
    from aerialarm.hosts import HOVER_CONTROLLER_FMU
    with pytest.raises(StudyMismatch, match="differs in controller_fmu"):
        run_study(scenario, 2, seed=1, out=tmp_path, workers=0, progress=False,
                  controller_fmu=HOVER_CONTROLLER_FMU)
    assert run_study(scenario, 2, seed=1, out=tmp_path, workers=0, progress=False).skipped == 4


def test_duplicate_and_foreign_rows_are_refused_with_file_and_line(scenario, stored,
                                                                   tmp_path):
    lines = stored.read_text().splitlines(keepends=True)
    assert len(lines) == 5
    stored.write_text("".join(lines + [lines[2]]))
    with pytest.raises(StudyMismatch, match=r"runs.csv:6: run 0 of 'fast poles' is stored "
                                            r"twice \(also line 3\)"):
        run_study(scenario, 2, seed=1, out=tmp_path, workers=0, progress=False)
    stored.write_text("".join(lines + [lines[0]]))  # a second writer's header
    with pytest.raises(StudyMismatch, match=r"runs.csv:6: not a row of this study"):
        run_study(scenario, 2, seed=1, out=tmp_path, workers=0, progress=False)
    with pytest.raises(StudyMismatch, match=r"runs.csv:6"):
        read_rows(stored)  # the summary command reads through the same checks
    stored.write_text("".join(lines))
    assert len(run_study(scenario, 2, seed=1, out=tmp_path, workers=0,
                         progress=False).rows) == 4


def test_bad_options_and_paths_are_refused_before_any_run(tmp_path, capsys):
    def refused(*args) -> str:
        started = time.monotonic()
        assert cli.main([str(SHORT), "-n", "1", *args]) == 2
        assert time.monotonic() - started < 20
        return capsys.readouterr().err
    assert "workers = -1" in refused("--workers", "-1", "--out", str(tmp_path))
    assert "retries = -1" in refused("--retries", "-1", "--out", str(tmp_path))
    with socket.socket() as s:  # a port that nobody listens on
        s.bind(("127.0.0.1", 0))
        dead = f"tcp://127.0.0.1:{s.getsockname()[1]}"
    assert "cannot reach the Dask scheduler" in refused("--scheduler", dead, "--out",
                                                        str(tmp_path))
    file = tmp_path / "file"
    file.write_text("")
    assert "cannot be written" in refused("--workers", "0", "--out", str(file))
    assert not list(tmp_path.glob("**/runs.csv"))


def test_a_contract_only_controller_runs_a_study(scenario, plant_fmu, client, tmp_path):
    import c_fmu

    pd = c_fmu.build(tmp_path)
    crash = c_fmu.build(tmp_path, "Crash", crash_after=3)
    rows = run_study(scenario, 1, seed=1, out=tmp_path / "pd", workers=0, progress=False,
                     controller_fmu=pd).rows
    assert len(rows) == 2 and all("lc_pole_x1" in r["not_applied"] for r in rows)
    assert read_rows(tmp_path / "pd" / "study_short" / "runs.csv")[0]["not_applied"] \
        == rows[0]["not_applied"]
    crashed = run_study(scenario, 1, seed=1, out=tmp_path / "crash", workers=0,
                        progress=False, controller_fmu=crash)
    assert not crashed.failed
    assert all(r["verdict"] == "unstable: the controller FMU crashed: signal 11 (SIGSEGV)"
               for r in crashed.rows)
    # On Dask too: the crash is the run's verdict, and the worker lives on.
    pids = set(client.run(os.getpid).values())
    on_dask = run_study(scenario, 2, seed=1, out=tmp_path / "dask", client=client,
                        progress=False, controller_fmu=crash)
    assert not on_dask.failed and len(on_dask.rows) == 4
    assert all("the controller FMU crashed: signal 11" in r["verdict"] for r in on_dask.rows)
    assert set(client.run(os.getpid).values()) == pids
