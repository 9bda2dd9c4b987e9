"""stripview.study against `stripview study -o study.json`: the same table here and on a Dask
LocalCluster of 2 worker processes, a corrupt run its row with an error."""

import json
import os
import subprocess

import pytest

import stripview

BIN = os.environ.get("STRIPVIEW_BIN", "stripview")
TENSIONS = (600, 1200, 1800, 2400)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    d = tmp_path_factory.mktemp("runs")
    for t in TENSIONS:
        subprocess.run([BIN, "demo", "--links", "50", "--across", "2", "--frames", "6", "--no-pins",
                        "--no-pulleys", "--tension", str(t), "-o", str(d / f"t{t}.svr")], check=True)
    (d / "bad.svr").write_bytes((d / "t600.svr").read_bytes()[:300])  # cut short
    out = d.parent / f"{d.name}-study.json"
    r = subprocess.run([BIN, "study", str(d), "-o", str(out)], capture_output=True, text=True)
    assert r.returncode == 2, r.stderr  # one run unreadable
    return str(d), json.loads(out.read_text())


def test_the_table_is_the_clis(runs):
    d, cli = runs
    t = stripview.study(d)
    assert t == cli
    rows = {os.path.basename(r["file"]): r for r in t["rows"]}
    assert len(rows) == len(TENSIONS) + 1
    assert rows["bad.svr"]["error"] and rows["bad.svr"]["frames"] is None
    peaks = [abs(rows[f"t{x}.svr"]["worst stress [MPa]"]) for x in TENSIONS]
    assert peaks == sorted(peaks) and peaks[0] < peaks[-1]
    assert [rows[f"t{x}.svr"]["tension [N]"] for x in TENSIONS] == list(TENSIONS)


def test_numbers_and_bad_arguments(runs):
    d, _ = runs
    t = stripview.study([os.path.join(d, "t600.svr")], numbers="frames,worst:strain")
    assert [c["name"] for c in t["columns"] if c["kind"] == "number"] == [
        "frames", "worst strain", "worst strain plate", "worst strain frame", "worst strain time [s]"]
    with pytest.raises(ValueError, match="--numbers"):
        stripview.study(d, numbers="bogus")
    with pytest.raises(TypeError, match="paths"):
        stripview.study(42)


@pytest.mark.filterwarnings("ignore::DeprecationWarning")  # tornado's, inside distributed
def test_a_dask_cluster_gives_the_same_table(runs):
    distributed = pytest.importorskip("distributed")
    d, cli = runs
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        assert stripview.study(d, client=client) == cli
        # the passes ran in the 2 worker processes, not here
        assert len(set(client.run(os.getpid).values()) - {os.getpid()}) == 2
        assert "study_run" in cluster.scheduler.task_prefixes  # dask's name of _study_run's tasks


def test_a_parameter_named_as_a_number_keeps_its_own_column(tmp_path):
    import numpy as np

    k = np.zeros((2, 3, 10))
    k[:, :, 0] = np.arange(3) * 0.0087
    k[:, :, 3] = k[:, :, 0] + 0.0087 * 1.001
    stress = np.zeros((2, 3, 4))
    stress[:, :, 0] = stress[:, :, 2] = 5
    path = str(tmp_path / "p.svr")
    stripview.write(path, [0.0, 0.01], [{"pitch": 0.0087}], np.zeros(3, dtype=int), k,
                    [("stress", "MPa", stress)], parameters={"frames": (7, ""), "load": (2, "kN")})
    row = stripview.study(path)["rows"][0]
    assert row["parameter frames"] == 7 and row["frames"] == 2 and row["load [kN]"] == 2
    assert row["strain max"] == pytest.approx(0.001, rel=1e-4) and row["stress max [MPa]"] == 5
