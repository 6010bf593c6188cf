"""Running a study: serially in this process, or on a Dask cluster.

By default a LocalCluster on this machine, one single-threaded worker process per core (an
FMU instance is driven by one thread; processes, not threads, give the parallelism). With a
scheduler address, an existing cluster: the tasks carry everything a run needs and the FMUs
reach the workers in a plugin (staging.py), so no file system is shared.

Every run is deterministic given its index, so a run lost with a worker is simply run again:
Dask reschedules the tasks of a dead worker, and `retries` re-runs a task that raised. Rows
are stored as their futures complete, so an interrupted study keeps what finished and the
same call resumes it.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import sys
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from .. import CONTROLLER_FMU, PLANT_FMU
from ..scenario import Scenario, resolve
from .draws import Bounds, draw
from .identity import identity, scenario_digest  # noqa: F401 - part of this module's API
from .progress import TextProgress
from .staging import FmuRef, FmuStaging, code_archive, read_fmu, stage
from .store import RunStore
from .tasks import RunTask, build_tasks, run_task, variant_labels

DEFAULT_OUT = Path("results") / "studies"


@dataclass
class StudyOutcome:
    directory: Path
    rows: list[dict]
    #: (index, variant) of the runs executed by this call, in order of completion.
    executed: list[tuple[int, str]] = field(default_factory=list)
    skipped: int = 0
    #: Runs whose task raised (after its retries): not stored, so a re-run retries them.
    failed: dict[tuple[int, str], str] = field(default_factory=dict)
    #: Seconds of the whole call, and of its computing part: from the first submitted run
    #: to the last result, without starting a cluster or staging the FMUs.
    wall_time: float = 0.0
    compute_time: float = 0.0
    workers: int = 0

    @property
    def runs_per_second(self) -> float:
        return len(self.executed) / self.compute_time if self.compute_time > 0 else 0.0


#: How long to try reaching a `--scheduler` before saying it cannot be reached.
SCHEDULER_TIMEOUT = 10.0


def row_checker(base_seed: int, bounds: Bounds, labels: list[str]):
    """check_row for the RunStore: a stored row must be one of this study's variants and
    carry exactly the draw this study gives its index (so that rows of another seed or
    other bounds are never counted, even where study.json was lost or edited)."""
    cache = {}

    def check(row: dict) -> str | None:
        index, variant = row.get("index"), row.get("variant")
        if variant not in labels:
            return f"variant {variant!r} is not one of this study's {labels}"
        if not isinstance(index, int) or index < 0:
            return f"index {index!r} is not a run index"
        if index not in cache:
            cache[index] = draw(base_seed, index, bounds).columns()
        for column, value in cache[index].items():
            if row.get(column) != value:
                return (f"run {index} has {column} = {row.get(column)!r}, but this study's draw "
                        f"{index} has {value!r}")
        return None

    return check


def run_on_worker(task: RunTask, plant: FmuRef, controller: FmuRef,
                  backend: str | None = None) -> dict:
    """The Dask task: one run, on the worker's staged copies of the FMUs."""
    return run_task(task, plant.staged_path(), controller.staged_path(), backend=backend)


def local_cluster(workers: int | None = None, **options):
    """One single-threaded worker process per core (or `workers`), over loopback; `options`
    go to distributed.LocalCluster (e.g. env for the workers)."""
    from distributed import LocalCluster

    n = workers or len(os.sched_getaffinity(0))
    return LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                        dashboard_address=":0", **options)


def run_study(scenario: Scenario | str | Path, n: int, *, seed: int = 1,
              out: Path | str = DEFAULT_OUT, variants: list[str] | None = None,
              bounds: Bounds | None = None, plant_fmu=PLANT_FMU, controller_fmu=CONTROLLER_FMU,
              client=None, scheduler: str | None = None, workers: int | None = None,
              fresh: bool = False, progress: bool = True, retries: int = 2,
              on_result: Callable[[dict], None] | None = None,
              write_report: bool = True, upload_code: bool = False) -> StudyOutcome:
    """Runs (or resumes) runs 0..n-1 of a study and returns every stored row.

    Execution: `client` (a distributed.Client) if given; else `scheduler` (an address);
    else `workers` = 0 runs serially in this process; else a LocalCluster of `workers`
    processes (one per core when None). `on_result(row)` is called after each run is
    stored (an exception from it, e.g. KeyboardInterrupt, stops the study; what is stored
    stays). Results go to `out`/<scenario>/. With `upload_code` the aerialarm package is
    sent to the workers too, for a cluster whose workers have only its requirements."""
    scenario = resolve(scenario)
    if isinstance(n, bool) or not isinstance(n, int) or n < 0:
        raise ValueError(f"number of runs {n!r} must be a whole number, not negative")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or workers < 0):
        raise ValueError(f"workers = {workers!r}: give 0 (serial, in this process) or a "
                         "positive number of worker processes")
    if isinstance(retries, bool) or not isinstance(retries, int) or retries < 0:
        raise ValueError(f"retries = {retries!r} must be a whole number, not negative")
    bounds = bounds or Bounds.from_deviations(scenario.deviations)
    labels = variants or variant_labels(scenario)
    unknown = sorted(set(labels) - set(variant_labels(scenario)))
    if unknown:
        raise ValueError(f"{scenario.name} has no variant {unknown} "
                         f"(variants: {variant_labels(scenario)})")
    plant_ref, plant_bytes = read_fmu(plant_fmu)
    controller_ref, controller_bytes = read_fmu(controller_fmu)
    directory = Path(out) / scenario.name
    store = RunStore(directory, identity(scenario, seed, bounds, plant_ref, controller_ref,
                                         variant_labels(scenario)),
                     fresh=fresh, check_row=row_checker(seed, bounds, variant_labels(scenario)))
    try:
        return _run(scenario, n, seed, bounds, labels, store, directory, plant_ref,
                    plant_bytes, controller_ref, controller_bytes, plant_fmu, client,
                    scheduler, workers, progress, retries, on_result, write_report,
                    upload_code)
    finally:
        store.close()


def _run(scenario, n, seed, bounds, labels, store, directory, plant_ref, plant_bytes,
         controller_ref, controller_bytes, plant_fmu, client, scheduler, workers, progress,
         retries, on_result, write_report, upload_code) -> StudyOutcome:
    wanted = [i for i in range(n) if any((i, v) not in store.done for v in labels)]
    tasks = [t for t in build_tasks(scenario, wanted, seed, bounds, variants=labels,
                                    plant_fmu=plant_fmu) if t.key not in store.done]
    outcome = StudyOutcome(directory=directory, rows=[], skipped=n * len(labels) - len(tasks))
    bar = TextProgress(n * len(labels), scenario.name, already=outcome.skipped) \
        if progress else None

    def stored(row: dict) -> None:
        store.append(row)
        outcome.executed.append((row["index"], row["variant"]))
        if bar:
            bar.update(stable=row["verdict"] == "stable")
        if on_result:
            on_result(row)

    def failed(task: RunTask, error: str) -> None:
        outcome.failed[task.key] = error
        if bar:
            bar.update(failed=True)

    started = time.perf_counter()
    computing = [started]

    def submitted() -> None:
        computing[0] = time.perf_counter()

    try:
        if tasks and client is None and scheduler is None and workers == 0:
            outcome.workers = 1
            # The very bytes study.json names, even if the FMUs are rebuilt meanwhile.
            plant_path = stage(plant_ref, plant_bytes)
            controller_path = stage(controller_ref, controller_bytes)
            for task in tasks:
                try:
                    row = run_task(task, plant_path, controller_path)
                except Exception as error:  # a failed run is reported, the study goes on
                    failed(task, f"{type(error).__name__}: {error}")
                    continue
                stored(row)
        elif tasks:
            archives = {plant_ref: plant_bytes, controller_ref: controller_bytes}
            with _client(client, scheduler, workers) as dask_client:
                outcome.workers = len(dask_client.scheduler_info(n_workers=-1)["workers"])
                _run_on_dask(dask_client, tasks, archives, retries, stored, failed, submitted,
                             upload_code)
    except BaseException as error:
        if bar:
            print(file=bar.stream)
        # Worth saying when there is something to resume: an interruption, or runs stored
        # before the failure (not when e.g. the scheduler could not be reached at all).
        if isinstance(error, KeyboardInterrupt) or outcome.executed:
            print(f"{scenario.name}: stopped with {len(store.done)} runs stored in "
                  f"{store.runs_path}; run the same study again to resume", file=sys.stderr)
        raise
    finally:
        ended = time.perf_counter()
        outcome.wall_time, outcome.compute_time = ended - started, ended - computing[0]
    order = {label: i for i, label in enumerate(variant_labels(scenario))}
    outcome.rows = sorted(store.rows(), key=lambda r: (r["index"], order.get(r["variant"], 0)))
    if outcome.failed:
        first = next(iter(outcome.failed.items()))
        print(f"{scenario.name}: {len(outcome.failed)} runs failed (not stored; a re-run "
              f"retries them), e.g. run {first[0]}: {first[1]}", file=sys.stderr)
    if write_report and outcome.rows:
        from .report import write_report as write

        write(directory, outcome.rows)
    return outcome


class _client:
    """The given client, or one on `scheduler`, or one on a new LocalCluster (closed on
    exit, with the cluster, only when this study created them)."""

    def __init__(self, client, scheduler, workers):
        self.given, self.scheduler, self.workers = client, scheduler, workers
        self.cluster = self.client = None

    def __enter__(self):
        if self.given is not None:
            return self.given
        from distributed import Client

        if self.scheduler is None:
            self.cluster = local_cluster(self.workers)
            self.client = Client(self.cluster)
            return self.client
        try:
            self.client = Client(self.scheduler, timeout=SCHEDULER_TIMEOUT)
        except (OSError, TimeoutError, ValueError) as error:
            raise RuntimeError(f"cannot reach the Dask scheduler at {self.scheduler!r} "
                               f"within {SCHEDULER_TIMEOUT:g} s ({type(error).__name__}: "
                               f"{error})") from None
        return self.client

    def __exit__(self, *exc):
        if self.client is not None:
            self.client.close()
        if self.cluster is not None:
            self.cluster.close()
        return False


def _run_on_dask(client, tasks: list[RunTask], archives: dict, retries: int, stored,
                 failed, submitted, upload_code: bool) -> None:
    from distributed import as_completed

    plant_ref, controller_ref = list(archives)
    if upload_code:
        client.upload_file(str(code_archive()))
    try:
        client.register_plugin(FmuStaging(archives))
    except Exception as error:
        if "aerialarm" in str(error):
            raise RuntimeError(f"the Dask workers cannot import the aerialarm package "
                               f"({error}): install it there, or pass upload_code=True "
                               "(--upload-code)") from error
        raise
    submitted()
    token = uuid.uuid4().hex[:8]  # keys unique to this call: a resumed study resubmits
    # Uploaded code is pure Python (a zip on sys.path cannot hold the compiled master), so
    # such workers run the FMPy loop, whose rows are the same; others use their default.
    backend = "fmpy" if upload_code else None
    futures = {client.submit(run_on_worker, task, plant_ref, controller_ref, backend,
                             key=f"{task.dask_key}-{token}", retries=retries): task
               for task in tasks}
    try:
        for future in as_completed(futures):
            task = futures[future]
            if future.status == "finished":
                stored(future.result())
            elif future.status == "cancelled":  # e.g. the scheduler restarted
                failed(task, "cancelled by the cluster")
            else:
                error = future.exception()
                failed(task, f"{type(error).__name__}: {error}")
            future.release()
    finally:
        pending = [f for f in futures if f.status == "pending"]
        if pending:
            client.cancel(pending)
