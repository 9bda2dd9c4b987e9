"""stripview: CVT chain results in and out of Python, with numpy arrays.

    import numpy as np, stripview

    stripview.write("run.svr", times, plate_types, plate_type, kinematics,
                    fields=[("stress", "MPa", stress)], parameters={"tension": (1500, "N")})
    with stripview.Writer("run.svr", plate_types, plate_type, fields=[("stress", "MPa")]) as w:
        for t, k, s in solver():               # a solver's output loop: readers follow the file
            w.append(t, k, [s])                # (plates, 10), [(plates, 4)]
    run = stripview.open("run.svr")            # the header only; frames are read when asked for
    run.times, run.fields, run.plate_count     # (frames,), [("stress", "MPa")], 1000
    k = run.kinematics(12)                     # (plates, 10) of frame 12
    s = run.field(12, "stress")                # (plates, 4): f0 g0 f1 g1
    h = stripview.history(run, [560], ["strain"])        # {"time", "columns", "values"}
    m = stripview.chain_map(run, "field:stress")         # {"values": (frames, plates), ...}
    e = stripview.envelope(run, "strain")                # {"max", "min", ...} per plate
    img = stripview.render("run.svr", "zoom=100&view=top", 1280, 720)   # (720, 1280, 4) uint8
    t = stripview.study("runs/", client=None)            # `stripview study`'s table; client: Dask

Array layouts (docs/python.md):
    kinematics  (frames, plates, 10): A.x A.y A.z B.x B.y B.z phi0 phi1 du0 du1, in metres and
                radians: A, B the deformed pin contact points (p = 0, 1), phi the twist
                angles, du the bending slopes at the ends
    a field     (frames, plates, 4): f0 g0 f1 g1, the value and its derivative per unit p at
                each end (a Hermite curve along the plate)
    body poses  (bodies, 8): position x y z, orientation quaternion w x y z, the body field

Bad arguments raise TypeError or ValueError naming the argument and what was expected,
before a byte is written; a bad file raises ValueError with the CLI's one line (file, frame,
plate, field).
"""

import numbers
import os

import numpy as np

from . import _stripview

__all__ = ["write", "Writer", "open", "Run", "Picture", "history", "chain_map", "envelope", "render", "study"]

KINEMATICS = ("A.x", "A.y", "A.z", "B.x", "B.y", "B.z", "phi0", "phi1", "du0", "du1")
FIELD_NUMBERS = ("f0", "g0", "f1", "g1")


def _array(name, value, ndim, last=None):
    """value as a C-contiguous float64 array of ndim dimensions (the last of size `last`)."""
    if isinstance(value, (str, bytes)) or value is None:
        raise TypeError(f"{name}: expected an array of numbers, got {type(value).__name__}")
    try:
        a = np.ascontiguousarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"{name}: expected an array of numbers") from None
    if a.ndim != ndim:
        raise ValueError(f"{name}: expected {ndim} dimensions, got shape {a.shape}")
    if last is not None and a.shape[-1] != last:
        raise ValueError(f"{name}: expected the last dimension {last}, got shape {a.shape}")
    return a


def _finite(name, a):
    # By slices of a million numbers: a mask of the whole run is a fresh allocation its size,
    # whose page faults cost more than the check.
    flat = a.reshape(-1)
    for start in range(0, flat.size, 1 << 20):
        part = flat[start:start + (1 << 20)]
        if not np.isfinite(part).all():
            where = np.unravel_index(start + int(np.argmax(~np.isfinite(part))), a.shape)
            raise ValueError(f"{name}: not finite at index {tuple(int(i) for i in where)} ({a[where]})")


def _plate_types(plate_types):
    if isinstance(plate_types, dict) or not isinstance(plate_types, (list, tuple)) or not plate_types:
        raise TypeError("plate_types: expected a non-empty list of dicts (name, pitch, length, height, "
                        "thickness, window_length, window_height)")
    known = {"name", "pitch", "length", "height", "thickness", "window_length", "window_height"}
    for i, t in enumerate(plate_types):
        if not isinstance(t, dict):
            raise TypeError(f"plate_types[{i}]: expected a dict, got {type(t).__name__}")
        unknown = set(t) - known
        if unknown:
            raise ValueError(f"plate_types[{i}]: unknown keys {sorted(unknown)} (known: {sorted(known)})")
        for k, v in t.items():
            if k != "name" and (not isinstance(v, numbers.Real) or not np.isfinite(v) or v <= 0):
                raise ValueError(f"plate_types[{i}]['{k}']: expected a positive number in metres, got {v!r}")
    return list(plate_types)


def _bodies(bodies, frames):
    """bodies checked: {"types", "type", "poses" (frames, bodies, 7), "field" (optional)}."""
    if not isinstance(bodies, dict):
        raise TypeError(f"bodies: expected a dict (types, type, poses, field), got {type(bodies).__name__}")
    unknown = set(bodies) - {"types", "type", "poses", "field"}
    if unknown:
        raise ValueError(f"bodies: unknown keys {sorted(unknown)} (known: field, poses, type, types)")
    types = bodies.get("types")
    if not isinstance(types, (list, tuple)) or not types:
        raise TypeError("bodies['types']: expected a non-empty list of dicts")
    kinds = {"pin": {"outline", "length"},
             "sheave": {"cone_half_angle", "inner_radius", "outer_radius", "hub_radius", "hub_length"},
             "mesh": {"vertices", "triangles"}}
    for i, t in enumerate(types):
        if not isinstance(t, dict) or t.get("kind") not in kinds:
            raise ValueError(f"bodies['types'][{i}]: expected a dict with kind 'pin', 'sheave' or 'mesh'")
        unknown = set(t) - kinds[t["kind"]] - {"name", "kind"}
        if unknown:
            raise ValueError(f"bodies['types'][{i}] ({t['kind']}): unknown keys {sorted(unknown)}")
    bt = np.asarray(bodies.get("type"))
    if bt.ndim != 1 or bt.size == 0 or not np.issubdtype(bt.dtype, np.integer):
        raise TypeError("bodies['type']: expected a 1-dimensional array of ints")
    if bt.min() < 0 or bt.max() >= len(types):
        raise ValueError(f"bodies['type']: indices must be in 0..{len(types) - 1}")
    poses = _array("bodies['poses']", bodies.get("poses"), 3, 7)
    if poses.shape[:2] != (frames, bt.size):
        raise ValueError(f"bodies['poses']: expected shape ({frames}, {bt.size}, 7), got {poses.shape}")
    _finite("bodies['poses']", poses)
    norms = np.linalg.norm(poses[:, :, 3:7], axis=2)
    if (norms == 0).any():
        f, b = (int(i) for i in np.argwhere(norms == 0)[0])
        raise ValueError(f"bodies['poses']: frame {f}, body {b}: the orientation quaternion is zero")
    field = bodies.get("field")
    if field is not None:
        if not isinstance(field, (list, tuple)) or len(field) != 3:
            raise TypeError("bodies['field']: expected a (name, unit, array) tuple")
        v = _array("bodies['field']", field[2], 2)
        if v.shape != (frames, bt.size):
            raise ValueError(f"bodies['field']: expected shape ({frames}, {bt.size}), got {v.shape}")
        _finite("bodies['field']", v)
        field = (str(field[0]), str(field[1]), v)
    return {"types": list(types), "type": bt.astype(np.uint32).tolist(), "poses": poses, "field": field}


def _parameters(parameters):
    """parameters as [(name, value, unit)]: a dict of name -> value or (value, unit), or None."""
    if parameters is None:
        return []
    if not isinstance(parameters, dict):
        raise TypeError(f"parameters: expected a dict of name -> value or (value, unit), got {type(parameters).__name__}")
    out = []
    for name, v in parameters.items():
        if not isinstance(name, str) or not name:
            raise TypeError(f"parameters: expected names that are non-empty str, got {name!r}")
        if isinstance(v, (tuple, list)):
            if len(v) != 2:
                raise TypeError(f"parameters['{name}']: expected a number or a (value, unit) pair, got {v!r}")
            value, unit = v
        else:
            value, unit = v, ""
        if not isinstance(value, numbers.Real) or isinstance(value, bool) or not np.isfinite(value):
            raise ValueError(f"parameters['{name}']: expected a finite number, got {value!r}")
        if not isinstance(unit, str):
            raise TypeError(f"parameters['{name}']: expected the unit as a str, got {unit!r}")
        out.append((name, float(value), unit))
    return out


def _chain(plate_types, plate_type):
    """plate_types and plate_type checked: (types, plate_type as a uint32 list, plate count)."""
    types = _plate_types(plate_types)
    pt = np.asarray(plate_type)
    if pt.ndim != 1 or pt.size == 0 or not np.issubdtype(pt.dtype, np.integer):
        raise TypeError(f"plate_type: expected a 1-dimensional array of ints, got {pt.dtype} of shape {pt.shape}")
    if pt.min() < 0 or pt.max() >= len(types):
        i = int(np.argmax((pt < 0) | (pt >= len(types))))
        raise ValueError(f"plate_type[{i}]: {int(pt[i])} is no index into plate_types ({len(types)} types)")
    return types, pt.astype(np.uint32).tolist(), int(pt.size)


def write(path, times, plate_types, plate_type, kinematics, fields, bodies=None, parameters=None):
    """Writes a results file (.svr, or .csv by its extension), all or nothing.

    times       (frames,) seconds, strictly increasing
    plate_types list of dicts: name, pitch, length, height, thickness, window_length,
                window_height (metres; missing keys take the demo plate's)
    plate_type  (plates,) int: each plate's index into plate_types
    kinematics  (frames, plates, 10): see the module's docstring
    fields      list of (name, unit, (frames, plates, 4)), at least one
    bodies      optional rigid bodies: {"types": [{"kind": "pin", "name", "outline" (N, 2),
                "length"} | {"kind": "sheave", "cone_half_angle", "inner_radius",
                "outer_radius", "hub_radius", "hub_length"} | {"kind": "mesh", "vertices"
                (N, 3), "triangles" (M, 3)}], "type": (bodies,) ints, "poses": (frames,
                bodies, 7) position x y z and orientation w x y z, "field": optional (name,
                unit, (frames, bodies))}; docs/solver-writer.md draws each kind's frame
    parameters  optional: what the run was made with, {"tension": (1500, "N"), "ratio": 1.6}
    """
    path = os.fspath(path)
    t = _array("times", times, 1)
    if t.size == 0:
        raise ValueError("times: expected at least one frame")
    _finite("times", t)
    if t.size > 1 and not (np.diff(t) > 0).all():
        i = int(np.argmax(np.diff(t) <= 0))
        raise ValueError(f"times: expected strictly increasing times; times[{i + 1}] = {t[i + 1]} "
                         f"follows times[{i}] = {t[i]}")
    types, pt, plates = _chain(plate_types, plate_type)
    params = _parameters(parameters)
    k = _array("kinematics", kinematics, 3, len(KINEMATICS))
    if k.shape[:2] != (t.size, plates):
        raise ValueError(f"kinematics: expected shape ({t.size}, {plates}, 10) (frames, plates, 10), got {k.shape}")
    _finite("kinematics", k)
    if not isinstance(fields, (list, tuple)) or not fields:
        raise TypeError("fields: expected a non-empty list of (name, unit, array) tuples")
    checked = []
    for i, f in enumerate(fields):
        if not isinstance(f, (list, tuple)) or len(f) != 3 or not isinstance(f[0], str) or not isinstance(f[1], str):
            raise TypeError(f"fields[{i}]: expected a (name, unit, array) tuple")
        v = _array(f"fields[{i}] ({f[0]})", f[2], 3, len(FIELD_NUMBERS))
        if v.shape[:2] != (t.size, plates):
            raise ValueError(f"fields[{i}] ({f[0]}): expected shape ({t.size}, {plates}, 4), got {v.shape}")
        _finite(f"fields[{i}] ({f[0]})", v)
        checked.append((f[0], f[1], v))
    names = [f[0] for f in checked]
    if len(set(names)) != len(names):
        raise ValueError(f"fields: the names {names} are not distinct")
    b = None if bodies is None else _bodies(bodies, t.size)
    _stripview.write(path, t, types, pt, k, checked, b, params)


class Writer:
    """A results file (.svr) written frame by frame, for a solver's output loop.

        with stripview.Writer("run.svr", plate_types, plate_type, [("stress", "MPa")],
                              parameters={"tension": (1500, "N")}, capacity=10000) as w:
            for t, k, s in solver():
                w.append(t, k, [s])     # kinematics (plates, 10), one (plates, 4) per field

    Readers follow the file while it grows (`stripview view --follow`, `open(...).refresh()`):
    each frame is published only once all its bytes are written. The file appears with its
    first frame. Leaving the `with` normally marks it complete; an exception (or a crash of
    the solver) leaves it with the frames appended, and `stripview info` says its writer did
    not finish. `capacity` is the most frames the file will hold (8 bytes each in its header).

    fields  list of (name, unit), at least one
    bodies  optional: {"types": [...], "type": (bodies,) ints, "field": optional (name, unit)},
            as write()'s without the poses, which come with each frame
    """

    def __init__(self, path, plate_types, plate_type, fields, bodies=None, parameters=None, capacity=100000):
        self.path = os.fspath(path)
        types, pt, self._plates = _chain(plate_types, plate_type)
        if not isinstance(fields, (list, tuple)) or not fields:
            raise TypeError("fields: expected a non-empty list of (name, unit) tuples")
        for i, f in enumerate(fields):
            if not isinstance(f, (list, tuple)) or len(f) != 2 or not all(isinstance(x, str) for x in f):
                raise TypeError(f"fields[{i}]: expected a (name, unit) tuple of str")
        names = [f[0] for f in fields]
        if len(set(names)) != len(names):
            raise ValueError(f"fields: the names {names} are not distinct")
        self._fields = [tuple(f) for f in fields]
        self._bodies = None
        if bodies is not None:
            if not isinstance(bodies, dict) or "poses" in bodies:
                raise TypeError("bodies: expected a dict (types, type, field) without poses: they come with append()")
            field = bodies.get("field")
            if field is not None and (not isinstance(field, (list, tuple)) or len(field) != 2):
                raise TypeError("bodies['field']: expected a (name, unit) tuple")
            count = np.asarray(bodies.get("type")).size
            b = _bodies({**bodies, "poses": np.tile([0, 0, 0, 1, 0, 0, 0], (1, max(count, 1), 1)),
                         "field": None if field is None else (field[0], field[1], np.zeros((1, max(count, 1))))}, 1)
            self._bodies = b
        if not isinstance(capacity, numbers.Integral) or not 1 <= capacity <= 1 << 24:
            raise ValueError(f"capacity: expected an int in 1..{1 << 24}, got {capacity!r}")
        self._last = None
        self._writer = _stripview.Appender(self.path, types, pt, [(n, u, None) for n, u in self._fields],
                                           self._bodies, _parameters(parameters), int(capacity))

    @property
    def frames(self):
        """Frames appended so far."""
        return self._writer.frames

    def append(self, time, kinematics, fields, body_poses=None, body_field=None):
        """Appends one frame at `time` (s, after the last frame's): kinematics (plates, 10),
        fields one (plates, 4) per field, body_poses (bodies, 7) x y z w qx qy qz and
        body_field (bodies,) where the file has bodies (and a body field)."""
        if not isinstance(time, numbers.Real) or not np.isfinite(time):
            raise ValueError(f"time: expected a finite number, got {time!r}")
        if self._last is not None and not time > self._last:
            raise ValueError(f"time: {time} is not after the last frame's {self._last} (times must increase)")
        k = _array("kinematics", kinematics, 2, len(KINEMATICS))
        if k.shape[0] != self._plates:
            raise ValueError(f"kinematics: expected shape ({self._plates}, 10), got {k.shape}")
        _finite("kinematics", k)
        if not isinstance(fields, (list, tuple)) or len(fields) != len(self._fields):
            raise TypeError(f"fields: expected a list of {len(self._fields)} arrays (plates, 4), one per field")
        values = []
        for i, v in enumerate(fields):
            a = _array(f"fields[{i}] ({self._fields[i][0]})", v, 2, len(FIELD_NUMBERS))
            if a.shape[0] != self._plates:
                raise ValueError(f"fields[{i}] ({self._fields[i][0]}): expected shape ({self._plates}, 4), got {a.shape}")
            _finite(f"fields[{i}] ({self._fields[i][0]})", a)
            values.append(a)
        poses = field = None
        if self._bodies is not None:
            n = len(self._bodies["type"])
            poses = _array("body_poses", body_poses, 2, 7)
            if poses.shape[0] != n:
                raise ValueError(f"body_poses: expected shape ({n}, 7), got {poses.shape}")
            _finite("body_poses", poses)
            if (np.linalg.norm(poses[:, 3:7], axis=1) == 0).any():
                b = int(np.argmax(np.linalg.norm(poses[:, 3:7], axis=1) == 0))
                raise ValueError(f"body_poses: body {b}: the orientation quaternion is zero")
            if self._bodies["field"] is not None:
                field = _array("body_field", body_field, 1)
                if field.shape != (n,):
                    raise ValueError(f"body_field: expected shape ({n},), got {field.shape}")
                _finite("body_field", field)
            elif body_field is not None:
                raise ValueError("body_field: the file's bodies carry no field")
        elif body_poses is not None:
            raise ValueError("body_poses: the file has no bodies")
        self._writer.append(float(time), k, values, poses, field)
        self._last = float(time)

    def finish(self):
        """Marks the file complete: followers stop waiting for frames."""
        self._writer.finish()

    def __enter__(self):
        return self

    def __exit__(self, kind, value, traceback):
        if kind is None:
            self.finish()
        return False


class Run:
    """An open results file: its header now, a frame's numbers when asked for."""

    def __init__(self, path):
        self._run = _stripview.Run(os.fspath(path))
        h = self._run.header()
        self.path = self._run.path
        self.version = h["version"]
        self.times = h["times"]
        self.plate_types = h["plate_types"]
        self.plate_type = h["plate_type"]
        self.fields = [tuple(f) for f in h["fields"]]
        self.body_types = h["body_types"]
        self.body_type = h["body_type"]
        self.body_field = h["body_field"]
        self.parameters = {name: value for name, value, _ in h["parameters"]}  # what it was made with
        self.parameter_units = {name: unit for name, _, unit in h["parameters"]}
        self.warnings = list(self._run.warnings)  # plausibility findings on the first frame

    @property
    def being_written(self):
        """True for a file whose writer has not finished (still appending, or stopped)."""
        return self._run.being_written

    def refresh(self):
        """A file being written: reads the frames published since; returns how many."""
        added = self._run.refresh()
        if added:
            self.times = self._run.header()["times"]
        return added

    @property
    def frame_count(self):
        return int(self.times.size)

    @property
    def plate_count(self):
        return int(self.plate_type.size)

    @property
    def body_count(self):
        return int(self.body_type.size)

    def kinematics(self, frame):
        """(plates, 10) of frame `frame`: A, B, phi0, phi1, du0, du1."""
        return self._run.kinematics(int(frame))

    def field(self, frame, field=0):
        """(plates, 4) f0 g0 f1 g1 of a field (its name or index) in frame `frame`."""
        return self._run.field(int(frame), field)

    def bodies(self, frame):
        """(bodies, 8): position, orientation w x y z and field of each rigid body."""
        return self._run.bodies(int(frame))

    def __repr__(self):
        return (f"<stripview.Run {self.path!r}: {self.plate_count} plates, {self.frame_count} frames, "
                f"fields {[f[0] for f in self.fields]}>")


def open(path, strict=False):  # noqa: A001 (the package's verb, as io.open)
    """Opens a results file (.svr or .csv): the header is read and checked, no frame yet.

    The plausibility checks of the first frame (`stripview info`'s warnings: strains past 5 %,
    a chord longer than its plate, ...) are in Run.warnings; strict=True makes them a
    ValueError, as `info --strict` exits 2.
    """
    run = Run(path)
    if strict and run.warnings:
        raise ValueError(f"{os.fspath(path)}: " + "; ".join(run.warnings))
    return run


def _run(run):
    if isinstance(run, Run):
        return run
    if isinstance(run, (str, os.PathLike)):
        return Run(run)
    raise TypeError(f"run: expected a stripview.Run or a path, got {type(run).__name__}")


def history(run, plates, quantities, probe=None):
    """Per frame the quantities of plates (and of a probe point): {"time", "columns", "values"
    (frames, columns)}, as `stripview history` writes them."""
    r = _run(run)
    plates = [int(p) for p in np.atleast_1d(plates)]
    if isinstance(quantities, str):
        quantities = [quantities]
    if probe is not None:
        probe = [float(x) for x in _array("probe", probe, 1, 3)]
    return _stripview.history(r._run, plates, list(quantities), probe)


def chain_map(run, quantity, by="plate", bins=400):
    """The quantity over time and plates (by="plate") or positions along the chain
    (by="position", `bins` columns): {"values" (frames, columns), "time", ...}."""
    return _stripview.chain_map(_run(run)._run, quantity, by, int(bins))


def envelope(run, quantity):
    """Per plate the largest and smallest value of the quantity over the run, and when."""
    return _stripview.envelope(_run(run)._run, quantity)


class Picture(np.ndarray):
    """An RGBA image, (height, width, 4) uint8, that Jupyter shows inline."""

    def _repr_png_(self):
        return _stripview.png(np.ascontiguousarray(self, dtype=np.uint8))

    def save(self, path, quality=92):
        """Writes the picture as PNG or JPEG by the extension, all or nothing (as `render -o`)."""
        _stripview.save(np.ascontiguousarray(self, dtype=np.uint8), os.fspath(path), int(quality))


def render(path, state="", width=1280, height=720, time=None, compare=None):
    """The picture `stripview render PATH --state STATE` draws, as a Picture (height, width, 4).

    state   the settings vocabulary ("zoom=100&view=top&colorby=strain", docs/settings.md)
    time    seconds (default: the state's time, else the first frame)
    compare a second run of the same chain, drawn as the state's layout says
    """
    for name, v in (("width", width), ("height", height)):
        if not isinstance(v, numbers.Integral) or not 16 <= v <= 8192:
            raise ValueError(f"{name}: expected an int in 16..8192, got {v!r}")
    if not isinstance(state, str):
        raise TypeError(f"state: expected a str, got {type(state).__name__}")
    image = _stripview.render(os.fspath(path), state, int(width), int(height),
                              None if time is None else float(time), "" if compare is None else os.fspath(compare))
    return image.view(Picture)


def _study_files(paths):
    """A path, a folder or a list of them -> the runs: a folder's .svr and .csv files by name,
    in the order `stripview study` takes them."""
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    if isinstance(paths, (bytes, dict)) or not hasattr(paths, "__iter__"):
        raise TypeError(f"paths: expected a path or a list of paths, got {type(paths).__name__}")
    files = []
    for p in paths:
        if not isinstance(p, (str, os.PathLike)):
            raise TypeError(f"paths: expected a path, got {type(p).__name__}")
        p = os.fspath(p)
        if not os.path.isdir(p):
            files.append(p)
            continue
        found = sorted(os.path.join(p, n) for n in os.listdir(p)
                       if n.lower().endswith((".svr", ".csv")) and not os.path.isdir(os.path.join(p, n)))
        if not found:
            raise ValueError(f"{p}: no .svr or .csv file in it")
        files += found
    if not files:
        raise ValueError("paths: no run given")
    return files


def _study_run(path):
    """One run's key numbers as JSON (what a worker hands back); its error when unreadable."""
    return _stripview.study_run(path)


def study(paths, client=None, numbers=""):
    """The table of `stripview study` (docs/study.md) over runs: files, folders or both.

    Each run is read in one streamed pass (`stripview info`'s) where it is stored: here, one
    after the other, or with client (a dask.distributed Client) on the cluster's workers
    (client.map; the workers must reach the files under the same paths and import stripview).
    numbers: as --numbers ("" the default list). Returns the JSON table as a dict:
    {"columns": [{"name", "kind", "quantity", "unit"}...], "rows": [{name: value}...]}; a run
    that cannot be read is its row with "error" set, the others are there.
    """
    import json

    if not isinstance(numbers, str):
        raise TypeError(f"numbers: expected a string, got {type(numbers).__name__}")
    files = _study_files(paths)
    if client is None:
        runs = [_study_run(f) for f in files]
    else:
        runs = client.gather(client.map(_study_run, files, pure=False))
    return json.loads(_stripview.study_table(runs, numbers))
