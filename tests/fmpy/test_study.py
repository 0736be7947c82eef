"""The parameter-study engine (harness/python/spine_fmpy/study) on the real FMUs and real Dask
processes: a LocalCluster of two worker processes, and a separately started `dask scheduler` with
two `dask worker` processes reached by address, give the same rows as a serial run; a worker
killed by its pid mid-study costs no sample; an interrupted study resumes without recomputing a
finished sample (the tasks the scheduler ran are counted); bad specs fail before anything runs,
with one line naming what is wrong.

The studies are short (case 3, 0.5 s and 2 s of simulated time at 0.1 ms) so the module runs in
tens of seconds: what is asserted is the engine, not the physics. The 16-sample grid varies EI and
the L1 target by ±0.2 mm and includes a lateral-deflection bound of 1e-4 mm, which the plant's
deflection passes within the first steps, so half its samples are fmi2Discard rows.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import REPO, fmu_path

sys.path.insert(0, str(REPO / "harness" / "python"))

from spine_fmpy.study import ResumeError, SpecError, load_spec, read_rows, run_study, samples  # noqa: E402
from spine_fmpy.study.runner import TASK_PREFIX  # noqa: E402

PYTHONPATH = str(REPO / "harness" / "python")

OUTPUTS = """
[outputs]
compression = { of = "plant.segment.L5_S1.compression" }
force_sum = { of = "plant.muscle.*.force", combine = "sum" }
peak_error = { of = "error.*", combine = "max_abs", take = "max" }
peak_force = { of = "plant.muscle.*.force", combine = "max", take = "max" }
"""


def grid_study(title: str, stop_s: float, parameters: str) -> str:
    """A grid study of case 3 at the default 0.1 ms keeping OUTPUTS."""
    return f"""
title = "{title}"
cases = [3]
[simulation]
stop = {stop_s}
step = 0.0001
[design]
method = "grid"
[parameters]
{parameters.strip()}
""" + OUTPUTS


SMALL = grid_study("engine test: 16 samples, half discarded", 0.5, """
"plant.beam.EI" = { bounds = [1.5e6, 2.3e6], levels = 4 }
"offset.L1" = { values = [-0.2, 0.2] }
"plant.stability.lateral_deflection_bound" = { values = [5.0, 1e-4] }
""")

LONGER = grid_study("engine test: 16 samples of 2 s", 2.0, """
"plant.beam.EI" = { bounds = [1.5e6, 2.3e6], levels = 4 }
"offset.L1" = { values = [-0.2, 0.2] }
"offset.L2" = { values = [-0.2, 0.2] }
""")


def write_spec(folder: Path, name: str, body: str) -> Path:
    """A spec file in `folder` naming the packaged FMUs."""
    plant, controller = fmu_path("SpinePlant"), fmu_path("NeuroFuzzyController")
    path = folder / f"{name}.toml"
    path.write_text(body + f'\n[fmus]\nplant = "{plant}"\ncontroller = "{controller}"\n', encoding="utf-8")
    return path


def comparable(rows: list[dict]) -> list[dict]:
    """Rows without the wall time (the only column that differs between runs)."""
    return [{k: v for k, v in row.items() if k != "wall_s"} for row in rows]


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("study")


@pytest.fixture(scope="module")
def small_spec(folder) -> Path:
    return write_spec(folder, "small", SMALL)


@pytest.fixture(scope="module")
def longer_spec(folder) -> Path:
    return write_spec(folder, "longer", LONGER)


@pytest.fixture(scope="module")
def small_serial(small_spec, folder):
    report = run_study(small_spec, folder / "small-serial.csv", serial=True)
    print(f"\nserial: {report.submitted} samples in {report.seconds:.2f} s ({report.throughput():.2f} samples/s)")
    return report


@pytest.fixture(scope="module")
def longer_serial(longer_spec, folder):
    report = run_study(longer_spec, folder / "longer-serial.csv", serial=True)
    print(f"\nserial: {report.submitted} samples in {report.seconds:.2f} s ({report.throughput():.2f} samples/s)")
    return report


@pytest.fixture(scope="module")
def client():
    """A LocalCluster of two worker processes (one thread each) and its client."""
    from distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    with Client(cluster) as c:
        yield c
    cluster.close()


def test_serial_run_writes_one_row_per_sample_with_statuses(small_serial):
    rows = small_serial.rows
    assert small_serial.complete and small_serial.total == len(rows) == 16
    assert [r["sample"] for r in rows] == list(range(16))
    statuses = small_serial.counts()
    assert statuses == {"ok": 8, "discard": 8}, statuses
    for row in rows:
        if row["plant.stability.lateral_deflection_bound"] < 1.0:
            assert row["status"] == "discard" and "fmi2Discard" in row["reason"], row
            assert row["compression"] is None
        else:
            assert row["status"] == "ok" and row["reason"] == "", row
            assert 0.0 < row["compression"] and 0.0 < row["force_sum"] and 0.0 < row["peak_force"]
    # The file under the final name is complete and holds the same rows.
    assert comparable(read_rows(small_serial.path)) == comparable(rows)
    assert not small_serial.path.with_name("small-serial.partial.csv").exists()


def test_local_cluster_of_two_workers_gives_the_serial_rows(small_spec, small_serial, folder):
    report = run_study(small_spec, folder / "small-local.csv", workers=2)
    print(f"\nLocalCluster, 2 workers: {report.submitted} samples in {report.seconds:.2f} s ({report.throughput():.2f} samples/s)")
    assert report.workers == 2 and report.submitted == 16 and report.complete
    assert comparable(report.rows) == comparable(small_serial.rows)


def test_separately_started_scheduler_and_workers_give_the_serial_rows(small_spec, small_serial, folder):
    """`dask scheduler` and two `dask worker` processes that cannot import spine_fmpy (started
    outside its folder, no PYTHONPATH): the study ships the package and the FMU files to them."""
    dask = Path(sys.executable).with_name("dask")
    scheduler_file = folder / "scheduler.json"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    processes = []
    try:
        processes.append(subprocess.Popen(
            [str(dask), "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard", "--scheduler-file", str(scheduler_file)],
            cwd=folder, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        ))
        # The scheduler creates the file before it has written it: wait for a whole JSON document.
        deadline = time.monotonic() + 60
        address = None
        while address is None and time.monotonic() < deadline:
            try:
                address = json.loads(scheduler_file.read_text())["address"]
            except (FileNotFoundError, json.JSONDecodeError, KeyError):
                time.sleep(0.1)
        assert address, f"the dask scheduler wrote no address to {scheduler_file} within 60 s"
        for i in range(2):
            processes.append(subprocess.Popen(
                [str(dask), "worker", address, "--nworkers", "1", "--nthreads", "1", "--no-dashboard",
                 "--local-directory", str(folder / f"worker-{i}")],
                cwd=folder, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            ))
        from distributed import Client

        with Client(address, timeout="60s") as c:
            c.wait_for_workers(2, timeout=60)
            assert not any(c.run(lambda: __import__("importlib.util").util.find_spec("spine_fmpy") is not None).values())
        done = subprocess.run(
            [sys.executable, "-m", "spine_fmpy.study", str(small_spec), "--scheduler", address, "--out", str(folder / "small-external.csv")],
            env={**env, "PYTHONPATH": PYTHONPATH}, capture_output=True, text=True, timeout=300,
        )
        assert done.returncode == 0, done.stderr
        assert "on 2 Dask worker(s)" in done.stdout, done.stdout
        print("\n" + done.stdout.strip())
    finally:
        for process in reversed(processes):
            process.terminate()
        for process in processes:
            try:
                process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                process.kill()
    rows = read_rows(folder / "small-external.csv")
    assert comparable(rows and sorted(rows, key=lambda r: r["sample"])) == comparable(small_serial.rows)


def test_a_worker_killed_mid_study_costs_no_sample(longer_spec, longer_serial, client, folder):
    killed = {}

    def kill_a_busy_worker(row, done):
        if killed:
            return
        busy = [address for address, keys in client.processing().items() if any(TASK_PREFIX in str(k) for k in keys)]
        assert busy, "no worker is running a sample after the first row"
        pid = client.run(os.getpid, workers=[busy[0]])[busy[0]]
        os.kill(pid, signal.SIGKILL)
        killed.update(pid=pid, done=done)

    report = run_study(longer_spec, folder / "longer-killed.csv", client=client, on_row=kill_a_busy_worker)
    assert killed and killed["done"] < 16, killed
    assert report.complete and report.counts() == {"ok": 16}, report.counts()
    assert comparable(report.rows) == comparable(longer_serial.rows)
    client.wait_for_workers(2, timeout=60)
    assert killed["pid"] not in client.run(os.getpid).values()


def test_an_interrupted_study_resumes_without_recomputing_finished_samples(longer_spec, longer_serial, client, folder):
    from distributed import get_task_stream

    out = folder / "longer-resumed.csv"
    partial = folder / "longer-resumed.partial.csv"
    study = subprocess.Popen(
        [sys.executable, "-m", "spine_fmpy.study", str(longer_spec), "--workers", "1", "--out", str(out)],
        env={**os.environ, "PYTHONPATH": PYTHONPATH}, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and study.poll() is None:
        if partial.is_file() and len(read_rows(partial)) >= 4:
            break
        time.sleep(0.05)
    study.send_signal(signal.SIGINT)
    _, stderr = study.communicate(timeout=120)
    assert study.returncode == 130, stderr
    assert "resume" in stderr and not out.exists()
    finished = {r["sample"] for r in read_rows(partial)}
    assert 4 <= len(finished) < 16, finished

    with get_task_stream(client) as stream:
        report = run_study(longer_spec, out, client=client)
    ran = {int(str(t["key"]).rsplit("-", 1)[1]) for t in stream.data if str(t["key"]).startswith(TASK_PREFIX)}
    assert report.reused == len(finished) and report.submitted == 16 - len(finished)
    assert ran == set(range(16)) - finished, (sorted(ran), sorted(finished))
    assert report.complete and out.is_file() and not partial.exists()
    assert comparable(sorted(read_rows(out), key=lambda r: r["sample"])) == comparable(longer_serial.rows)

    again = run_study(longer_spec, out, client=client)
    assert again.submitted == 0 and again.reused == 16


def test_resuming_with_another_study_is_refused(small_spec, folder, small_serial):
    other = write_spec(folder, "other", SMALL.replace("stop = 0.5", "stop = 0.6", 1))
    with pytest.raises(ResumeError, match="different study"):
        run_study(other, small_serial.path, serial=True)


BAD_SPECS = [
    ("unknown parameter", ('"plant.beam.EI"', '"plant.beam.EJ"'), "plant FMU has no variable `beam.EJ` (did you mean beam.EI"),
    ("empty range", ("bounds = [1.5e6, 2.3e6]", "bounds = [2.3e6, 2.3e6]"), "empty range"),
    ("distribution SALib lacks", ('method = "grid"', 'method = "sobol"\nn = 4'), None),
    ("missing FMU", ("SpinePlant.fmu", "NoSuchPlant.fmu"), "NoSuchPlant.fmu does not exist"),
    ("unknown output", ("L5_S1.compression", "L5_S2.compression"), "matches no output"),
    ("unknown controller parameter", ('"offset.L1"', '"controller.eta_typo"'), "controller FMU has no variable"),
    ("group in a grid", ("{ values = [-0.2, 0.2] }", '{ values = [-0.2, 0.2], group = "offsets" }'), "a grid has no groups"),
]


def bad_spec(folder: Path, name: str, change, message: str) -> tuple[Path, str]:
    """The small spec with one mistake; returns its path and the expected message."""
    body = SMALL
    if name == "distribution SALib lacks":
        body = SMALL.replace(change[0], change[1])
        body = body.replace('{ bounds = [1.5e6, 2.3e6], levels = 4 }', '{ bounds = [1.5e6, 2.3e6], distribution = "gamma" }')
        body = body.replace('{ values = [-0.2, 0.2] }', '{ bounds = [-0.2, 0.2] }').replace('{ values = [5.0, 1e-4] }', '{ bounds = [1.0, 5.0] }')
        message = "SALib refuses distribution = 'gamma'"
    spec = write_spec(folder, f"bad-{name.replace(' ', '-')}", body)
    if name == "missing FMU":
        spec.write_text(spec.read_text().replace(*change))
    elif name != "distribution SALib lacks":
        spec.write_text(spec.read_text().replace(*change, 1))
    return spec, message


@pytest.mark.parametrize("name,change,message", BAD_SPECS, ids=[b[0] for b in BAD_SPECS])
def test_bad_specs_fail_with_one_line_naming_what_is_wrong(folder, name, change, message):
    spec, message = bad_spec(folder, name, change, message)
    with pytest.raises(SpecError) as error:
        load_spec(spec)
    text = str(error.value)
    assert "\n" not in text and text.startswith(str(spec)) and message in text, text


def test_a_bad_spec_on_the_command_line_exits_2_before_any_sample_runs(folder):
    spec, message = bad_spec(folder, *BAD_SPECS[0])
    out = folder / "bad-cli.csv"
    done = subprocess.run(
        [sys.executable, "-m", "spine_fmpy.study", str(spec), "--out", str(out)],
        env={**os.environ, "PYTHONPATH": PYTHONPATH}, capture_output=True, text=True, timeout=120,
    )
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.strip().count("\n") == 0 and message in done.stderr, done.stderr
    written = list(folder.glob("bad-cli*"))
    assert not written, f"a bad spec wrote {written}"


def test_designs_draw_the_documented_number_of_samples(folder):
    sobol = write_spec(folder, "sobol", SMALL.replace('method = "grid"', 'method = "sobol"\nn = 8\nseed = 3')
                       .replace('{ bounds = [1.5e6, 2.3e6], levels = 4 }', '{ bounds = [1.5e6, 2.3e6] }')
                       .replace('{ values = [-0.2, 0.2] }', '{ bounds = [-0.2, 0.2], distribution = "norm" }')
                       .replace('{ values = [5.0, 1e-4] }', '{ bounds = [1.0, 5.0] }'))
    spec = load_spec(sobol)
    drawn = samples(spec)
    assert len(drawn) == 8 * (3 + 2)  # Saltelli without second order: N·(D + 2)
    assert drawn == samples(load_spec(sobol)), "a seeded design must draw the same samples again"
    morris = write_spec(folder, "morris", SMALL.replace('method = "grid"', 'method = "morris"\nn = 3\nseed = 1')
                        .replace('{ bounds = [1.5e6, 2.3e6], levels = 4 }', '{ bounds = [1.5e6, 2.3e6] }')
                        .replace('{ values = [-0.2, 0.2] }', '{ bounds = [-0.2, 0.2] }')
                        .replace('{ values = [5.0, 1e-4] }', '{ bounds = [1.0, 5.0] }'))
    assert len(samples(load_spec(morris))) == 3 * (3 + 1)  # trajectories · (D + 1)


def test_a_study_stopped_after_its_last_row_completes_on_resume(small_spec, small_serial, folder):
    """Every row written but the rename to the final name not done (killed in between): resuming
    runs nothing and completes the file."""
    out = folder / "small-last-row.csv"
    partial = folder / "small-last-row.partial.csv"
    partial.write_bytes(small_serial.path.read_bytes())
    meta = small_serial.path.with_name("small-serial.study.json").read_text()
    out.with_name("small-last-row.study.json").write_text(meta.replace('"complete": true', '"complete": false'))
    report = run_study(small_spec, out, serial=True)
    assert report.submitted == 0 and report.reused == 16 and report.complete
    assert out.is_file() and not partial.exists()
