"""The Python package against the CLI: files written here read by `stripview convert` (its
CSV parsed by numpy), runs opened here compared with `stripview info --json`, `history`, and
pictures with `stripview render` decoded by ffmpeg (a decoder other than ours)."""

import json
import os
import shutil
import subprocess

import numpy as np
import pytest

import stripview

BIN = os.environ.get("STRIPVIEW_BIN", "stripview")
TYPE = {"name": "p", "pitch": 0.0087, "length": 0.0137, "height": 0.006, "thickness": 0.0014,
        "window_length": 0.0104, "window_height": 0.003}


def cli(*args):
    return subprocess.run([BIN, *map(str, args)], check=True, capture_output=True, text=True).stdout


def straight_run(frames=3, plates=5, seed=1):
    """A straight row of plates, pitch apart, with small random deformations."""
    rng = np.random.default_rng(seed)
    times = np.arange(frames) * 0.01
    k = np.zeros((frames, plates, 10))
    x = np.arange(plates) * TYPE["pitch"]
    k[:, :, 0] = x
    k[:, :, 3] = x + TYPE["pitch"] * (1 + 1e-3 * rng.standard_normal((frames, plates)))
    k[:, :, 6:10] = 1e-3 * rng.standard_normal((frames, plates, 4))
    stress = np.zeros((frames, plates, 4))
    stress[:, :, 0] = 100 + 10 * rng.standard_normal((frames, plates))
    stress[:, :, 2] = stress[:, :, 0] + 1
    temp = np.zeros((frames, plates, 4))
    temp[:, :, 0] = temp[:, :, 2] = 20 + rng.random((frames, plates))
    return times, k, [("stress", "MPa", stress), ("temperatur", "°C", temp)]


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    path = tmp_path_factory.mktemp("demo") / "demo.svr"
    cli("demo", "-o", path)
    return path


def decode(path):
    """RGBA pixels of an image file through ffmpeg."""
    out = subprocess.run(["ffmpeg", "-v", "error", "-i", str(path), "-f", "rawvideo", "-pix_fmt", "rgba", "-"],
                         check=True, capture_output=True).stdout
    return np.frombuffer(out, dtype=np.uint8)


def test_written_run_reads_back_through_the_cli(tmp_path):
    times, k, fields = straight_run()
    path = tmp_path / "run.svr"
    stripview.write(path, times, [TYPE], np.zeros(5, dtype=int), k, fields)
    cli("convert", path, "-o", tmp_path / "run.csv")
    rows = [line for line in (tmp_path / "run.csv").read_text(encoding="utf-8").splitlines()
            if line and not line.startswith("#")]
    header = rows[0].split(",")
    table = np.array([[float(v) for v in r.split(",")] for r in rows[1:]])
    assert table.shape[0] == 3 * 5
    col = {name: i for i, name in enumerate(header)}
    got = table[:, [col[c] for c in ("Ax", "Ay", "Az", "Bx", "By", "Bz", "phi0", "phi1", "du0", "du1")]]
    np.testing.assert_allclose(got, k.reshape(-1, 10), rtol=1e-6, atol=1e-9)
    info = json.loads(cli("info", path, "--json"))
    assert info["plates"] == 5 and info["frames"] == 3
    assert [(f["name"], f["unit"]) for f in info["fields"]] == [("stress", "MPa"), ("temperatur", "°C")]
    assert info["fields"][0]["max"] == pytest.approx(fields[0][2][:, :, [0, 2]].max(), rel=1e-6)


def test_open_gives_the_header_and_frames_info_gives(demo):
    run = stripview.open(demo)
    info = json.loads(cli("info", demo, "--json"))
    assert (run.plate_count, run.frame_count, run.body_count) == (info["plates"], info["frames"], info["body_count"])
    assert run.times[0] == info["time_range"][0] and run.times[-1] == info["time_range"][1]
    assert [f[0] for f in run.fields] == [f["name"] for f in info["fields"]]
    assert [t["pitch"] for t in run.plate_types] == [t["pitch"] for t in info["plate_types"]]
    k = run.kinematics(10)
    assert k.shape == (1000, 10)
    chord = np.linalg.norm(k[:, 3:6] - k[:, 0:3], axis=1)
    pitch = np.array([t["pitch"] for t in run.plate_types])[run.plate_type]
    assert np.abs(chord / pitch - 1).max() < 0.01  # a working chain: strains of a few per mille
    stress = run.field(10, "stress")
    assert stress.shape == (1000, 4)
    assert run.bodies(0).shape == (204, 8)
    np.testing.assert_allclose(np.linalg.norm(run.bodies(0)[:, 3:7], axis=1), 1, atol=1e-6)


def test_the_demo_read_and_written_again_is_the_same_file(demo, tmp_path):
    """Every plate field, the pins and sheaves: write(open(demo)) gives the demo's bytes."""
    run = stripview.open(demo)
    frames = range(run.frame_count)
    kinematics = np.stack([run.kinematics(k) for k in frames])
    fields = [(name, unit, np.stack([run.field(k, i) for k in frames])) for i, (name, unit) in enumerate(run.fields)]
    poses = np.stack([run.bodies(k) for k in frames])
    bodies = {"types": run.body_types, "type": run.body_type, "poses": poses[:, :, :7]}
    assert [t["kind"] for t in run.body_types] == ["sheave", "sheave", "pin"]
    assert run.parameters["tension"] == 1500 and run.parameter_units["tension"] == "N"
    parameters = {name: (value, run.parameter_units[name]) for name, value in run.parameters.items()}
    again = tmp_path / "again.svr"
    stripview.write(again, run.times, run.plate_types, run.plate_type, kinematics, fields, bodies=bodies,
                    parameters=parameters)
    assert again.read_bytes() == demo.read_bytes()
    # and the same run through CSV and convert, as the docs promise
    cli("convert", again, "-o", tmp_path / "again.csv")
    cli("convert", tmp_path / "again.csv", "-o", tmp_path / "through-csv.svr")
    assert (tmp_path / "through-csv.svr").read_bytes() == demo.read_bytes()


def test_a_body_field_is_written_and_read(tmp_path):
    times, k, fields = straight_run()
    pin = {"kind": "pin", "name": "pin", "outline": [[0, 0], [0.001, 0], [0.001, 0.002], [0, 0.002]], "length": 0.02}
    poses = np.zeros((3, 2, 7))
    poses[:, :, 3] = 1  # identity orientations
    poses[:, 1, 0] = 0.01
    force = np.arange(6.0).reshape(3, 2) * 100
    bodies = {"types": [pin], "type": [0, 0], "poses": poses, "field": ("contact force", "N", force)}
    path = tmp_path / "pins.svr"
    stripview.write(path, times, [TYPE], np.zeros(5, dtype=int), k, fields, bodies=bodies)
    run = stripview.open(path)
    assert run.body_count == 2 and run.body_field == ("contact force", "N")
    np.testing.assert_allclose(run.bodies(2)[:, 7], force[2], rtol=1e-6)
    np.testing.assert_allclose(run.bodies(1)[:, :3], poses[1, :, :3], atol=1e-7)
    info = json.loads(cli("info", path, "--json"))
    assert info["body_field"]["name"] == "contact force" and info["body_count"] == 2
    bad = dict(bodies, poses=np.zeros((3, 2, 7)))
    with pytest.raises(ValueError, match=r"frame 0, body 0: the orientation quaternion is zero"):
        stripview.write(tmp_path / "bad.svr", times, [TYPE], np.zeros(5, dtype=int), k, fields, bodies=bad)
    assert not (tmp_path / "bad.svr").exists()


def test_envelope_and_history_equal_the_cli(demo, tmp_path):
    info = json.loads(cli("info", demo, "--json"))
    worst = {w["quantity"]: w for w in info["worst"]}
    e = stripview.envelope(demo, "field:stress")
    w = worst["field:stress"]
    assert int(np.nanargmax(e["max"])) == w["plate"]
    assert e["global_max"] == pytest.approx(w["value"])
    h = stripview.history(demo, [560], ["strain"])
    cli("history", demo, "--plates", "560", "--quantity", "strain", "-o", tmp_path / "h.csv")
    table = np.loadtxt(tmp_path / "h.csv", delimiter=",", skiprows=1)
    np.testing.assert_allclose(h["time"], table[:, 0], rtol=1e-15)
    np.testing.assert_allclose(h["values"][:, 0], table[:, 1], rtol=1e-12)
    m = stripview.chain_map(demo, "field:stress")
    assert m["values"].shape == (120, 1000)
    assert np.nanmax(m["values"]) == pytest.approx(w["value"], rel=1e-6)


def test_render_is_the_clis_picture(demo, tmp_path):
    state = "zoom=100&view=top&time=0.5"
    img = stripview.render(demo, state, 320, 180)
    assert img.shape == (180, 320, 4) and img.dtype == np.uint8
    cli("render", demo, "--state", state, "--width", 320, "--height", 180, "-o", tmp_path / "cli.png")
    assert np.array_equal(decode(tmp_path / "cli.png"), img.reshape(-1))
    (tmp_path / "repr.png").write_bytes(img._repr_png_())
    assert np.array_equal(decode(tmp_path / "repr.png"), img.reshape(-1))
    img.save(tmp_path / "saved.jpg")
    assert (tmp_path / "saved.jpg").read_bytes()[:3] == b"\xff\xd8\xff"


BAD_WRITES = [
    # (what is changed, the exception, words the message must hold)
    ("times", lambda a: a.update(times=np.array([0.0, 0.02, 0.01])), ValueError, "times: expected strictly increasing"),
    ("times", lambda a: a.update(times=np.array([0.0, np.nan, 0.02])), ValueError, "times: not finite"),
    ("times", lambda a: a.update(times="0,1,2"), TypeError, "times: expected an array"),
    ("kinematics", lambda a: a.update(kinematics=a["kinematics"][:, :4]), ValueError, "kinematics: expected shape (3, 5, 10)"),
    ("kinematics", lambda a: a["kinematics"].__setitem__((1, 2, 7), np.inf), ValueError, "kinematics: not finite at index (1, 2, 7)"),
    ("plate_type", lambda a: a.update(plate_type=np.array([0, 0, 1, 0, 0])), ValueError, "plate_type[2]: 1 is no index"),
    ("plate_type", lambda a: a.update(plate_type=np.zeros(5)), TypeError, "plate_type: expected a 1-dimensional array of ints"),
    ("plate_types", lambda a: a.update(plate_types=[dict(TYPE, pitch=-1)]), ValueError, "plate_types[0]['pitch']"),
    ("plate_types", lambda a: a.update(plate_types=[dict(TYPE, colour=1)]), ValueError, "unknown keys ['colour']"),
    ("fields", lambda a: a.update(fields=[]), TypeError, "fields: expected a non-empty list"),
    ("fields", lambda a: a["fields"].append(("stress", "MPa", a["fields"][0][2])), ValueError, "not distinct"),
    ("fields", lambda a: a.update(fields=[("s", "MPa", np.zeros((3, 5, 3)))]), ValueError, "fields[0] (s): expected the last dimension 4"),
]


@pytest.mark.parametrize("what,change,error,words", BAD_WRITES, ids=[f"{b[0]}-{i}" for i, b in enumerate(BAD_WRITES)])
def test_bad_arguments_name_themselves_and_write_nothing(tmp_path, what, change, error, words):
    times, k, fields = straight_run()
    args = dict(times=times, plate_types=[TYPE], plate_type=np.zeros(5, dtype=int), kinematics=k, fields=fields)
    change(args)
    path = tmp_path / "run.svr"
    with pytest.raises(error) as e:
        stripview.write(path, **args)
    assert words in str(e.value)
    assert list(tmp_path.iterdir()) == []


def test_a_number_past_the_first_slice_of_the_finite_check_is_named(tmp_path):
    # The check goes by slices of 2^20 numbers: a NaN in a later one, at its index.
    k = np.zeros((300, 1000, 10))
    k[:, :, 3] = 0.0087
    k[250, 7, 3] = np.nan
    fields = [("stress", "MPa", np.zeros((300, 1000, 4)))]
    with pytest.raises(ValueError) as e:
        stripview.write(tmp_path / "run.svr", np.arange(300) * 1e-3, [TYPE], np.zeros(1000, dtype=int), k, fields)
    assert "kinematics: not finite at index (250, 7, 3) (nan)" in str(e.value)
    assert list(tmp_path.iterdir()) == []


def test_a_plate_longer_than_its_type_is_refused_by_the_library(tmp_path):
    times, k, fields = straight_run()
    with pytest.raises(ValueError) as e:
        stripview.write(tmp_path / "run.svr", times, [dict(TYPE, length=0.005)], np.zeros(5, dtype=int), k, fields)
    assert "run.svr" in str(e.value)
    assert list(tmp_path.iterdir()) == []


def test_implausible_runs_warn_and_strict_refuses(tmp_path):
    times, k, fields = straight_run()
    good = tmp_path / "good.svr"
    stripview.write(good, times, [TYPE], np.zeros(5, dtype=int), k, fields)
    assert stripview.open(good, strict=True).warnings == []
    k[:, :, 3:6] *= 1000  # B in mm, the plate type in m: strains of about 1000
    bad = tmp_path / "mm.svr"
    stripview.write(bad, times, [TYPE], np.zeros(5, dtype=int), k, fields)
    run = stripview.open(bad)
    assert any("strain" in w for w in run.warnings), run.warnings
    info = json.loads(cli("info", bad, "--json"))
    assert run.warnings and len(info["warnings"]) >= 1
    with pytest.raises(ValueError, match="mm.svr: .*strain"):
        stripview.open(bad, strict=True)


def test_bad_files_and_requests_are_one_line_errors(demo, tmp_path):
    broken = tmp_path / "broken.svr"
    broken.write_bytes(demo.read_bytes()[:4000])
    with pytest.raises(ValueError, match="broken.svr"):
        stripview.open(broken)
    run = stripview.open(demo)
    with pytest.raises(IndexError, match="frame 120 is out of range"):
        run.kinematics(120)
    with pytest.raises(KeyError, match="no field 'heat'"):
        run.field(0, "heat")
    with pytest.raises(ValueError, match="quantity"):
        stripview.envelope(run, "nonsense")
    with pytest.raises(ValueError, match="zoom"):
        stripview.render(demo, "zoom=-3", 64, 64)
    with pytest.raises(ValueError, match="width"):
        stripview.render(demo, "", 4, 64)
    with pytest.raises(ValueError, match=".tiff"):
        stripview.render(demo, "", 64, 64).save(tmp_path / "x.tiff")
    assert not (tmp_path / "x.tiff").exists()


def test_the_example_notebook_runs(demo, tmp_path):
    import nbclient  # Debian's python3-nbclient (scripts/deps.sh): the notebook runs in CI
    import nbformat
    here = os.path.dirname(os.path.abspath(__file__))
    nb = nbformat.read(os.path.join(here, "..", "examples", "quickstart.ipynb"), as_version=4)
    os.environ["STRIPVIEW_DEMO"] = str(demo)
    os.environ.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")  # ipykernel 6 on Python 3.11: a debugger note
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    assert not [o for o in outputs if o.output_type == "error"]
    pictures = [o for o in outputs if "image/png" in o.get("data", {})]
    assert len(pictures) == 1  # the render, shown inline by _repr_png_
    assert (tmp_path / "wave.svr").exists()


def test_parameters_are_written_and_info_lists_them(tmp_path):
    times, k, fields = straight_run()
    path = tmp_path / "run.svr"
    stripview.write(path, times, [TYPE], np.zeros(5, dtype=int), k, fields,
                    parameters={"tension": (1200, "N"), "ratio": 1.8})
    info = json.loads(cli("info", path, "--json"))
    assert info["parameters"] == {"tension": {"value": 1200, "unit": "N"}, "ratio": {"value": 1.8, "unit": ""}}
    run = stripview.open(path)
    assert run.parameters == {"tension": 1200.0, "ratio": 1.8}
    for bad, error in (({"": 1}, TypeError), ({"t": float("nan")}, ValueError), ({"t": (1, 2, 3)}, TypeError),
                       ({"t": "high"}, ValueError), ([("t", 1)], TypeError)):
        with pytest.raises(error, match="parameters"):
            stripview.write(tmp_path / "bad.svr", times, [TYPE], np.zeros(5, dtype=int), k, fields, parameters=bad)
    assert not (tmp_path / "bad.svr").exists()


def _append_all(writer, times, k, fields):
    for f in range(times.size):
        writer.append(float(times[f]), k[f], [v[f] for _, _, v in fields])


def test_the_writer_appends_frames_that_a_reader_follows(tmp_path):
    times, k, fields = straight_run(frames=6)
    path = tmp_path / "appended.svr"
    with stripview.Writer(path, [TYPE], np.zeros(5, dtype=int), [(n, u) for n, u, _ in fields],
                          parameters={"tension": (1200, "N")}, capacity=6) as w:
        assert not path.exists()  # nothing at the name before the first frame
        w.append(float(times[0]), k[0], [v[0] for _, _, v in fields])
        run = stripview.open(path)
        assert run.being_written and run.frame_count == 1
        assert json.loads(cli("info", path, "--json"))["being_written"] is True
        for f in range(1, 6):
            w.append(float(times[f]), k[f], [v[f] for _, _, v in fields])
            assert run.refresh() == 1 and run.frame_count == f + 1
            np.testing.assert_allclose(run.field(f, "stress"), fields[0][2][f], rtol=1e-6)
    assert run.refresh() == 0 and not run.being_written
    # Finished with every slot used: the same bytes as write() of the whole run.
    stripview.write(tmp_path / "whole.svr", times, [TYPE], np.zeros(5, dtype=int), k, fields,
                    parameters={"tension": (1200, "N")})
    assert path.read_bytes() == (tmp_path / "whole.svr").read_bytes()


def test_a_writer_stopped_by_an_exception_leaves_its_frames(tmp_path):
    times, k, fields = straight_run(frames=4)
    path = tmp_path / "stopped.svr"
    with pytest.raises(RuntimeError, match="solver diverged"):
        with stripview.Writer(path, [TYPE], np.zeros(5, dtype=int), [(n, u) for n, u, _ in fields]) as w:
            _append_all(w, times[:3], k, fields)
            raise RuntimeError("solver diverged")
    info = json.loads(cli("info", path, "--json"))
    assert info["frames"] == 3 and info["being_written"] is True and info["frame_capacity"] == 100000
    assert "being written" in cli("info", path)


def test_bad_appends_name_the_argument_and_publish_nothing(tmp_path):
    times, k, fields = straight_run(frames=2)
    path = tmp_path / "run.svr"
    w = stripview.Writer(path, [TYPE], np.zeros(5, dtype=int), [(n, u) for n, u, _ in fields], capacity=2)
    w.append(0.0, k[0], [v[0] for _, _, v in fields])
    for args, error, words in (
            ((0.0, k[1], [v[1] for _, _, v in fields]), ValueError, "not after the last"),
            ((1.0, k[1][:4], [v[1] for _, _, v in fields]), ValueError, "kinematics: expected shape"),
            ((1.0, k[1], [fields[0][2][1]]), TypeError, "fields: expected a list of 2"),
            ((1.0, k[1], [v[1] for _, _, v in fields], np.zeros((1, 7))), ValueError, "body_poses"),
            ((float("inf"), k[1], [v[1] for _, _, v in fields]), ValueError, "time")):
        with pytest.raises(error, match=words):
            w.append(*args)
    assert stripview.open(path).frame_count == 1
    w.append(1.0, k[1], [v[1] for _, _, v in fields])
    with pytest.raises(ValueError, match="room for 2 frames"):
        w.append(2.0, k[1], [v[1] for _, _, v in fields])
    w.finish()
    assert stripview.open(path).frame_count == 2
    with pytest.raises(ValueError, match="capacity"):
        stripview.Writer(tmp_path / "x.svr", [TYPE], np.zeros(5, dtype=int), [("s", "MPa")], capacity=0)
