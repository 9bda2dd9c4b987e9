#!/usr/bin/env bash
# python/tests/pip-install.sh PYTHON BUILD_DIR (ctest python.pip_install): `pip install
# ./python` offline (--no-index: nothing from PyPI) into a new virtual environment that sees
# Debian's numpy, then the package imported from another folder and used once.
set -euo pipefail
python=$1 build=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$python" -m venv --system-site-packages "$work/venv"
STRIPVIEW_BUILD_DIR=$build "$work/venv/bin/pip" install --no-index --quiet "$root/python"
cd "$work"
"$work/venv/bin/python" - <<'PY'
import numpy as np, stripview
assert stripview.__file__.startswith(__import__("sys").prefix), stripview.__file__  # the installed copy
t = {"name": "p", "pitch": 0.0087, "length": 0.0137, "height": 0.006, "thickness": 0.0014,
     "window_length": 0.0104, "window_height": 0.003}
k = np.zeros((2, 3, 10)); k[:, :, 0] = np.arange(3) * 0.0087; k[:, :, 3] = k[:, :, 0] + 0.0087
stripview.write("run.svr", [0.0, 0.1], [t], [0, 0, 0], k, [("stress", "MPa", np.ones((2, 3, 4)))])
r = stripview.open("run.svr")
assert (r.plate_count, r.frame_count) == (3, 2), r
print("pip install ./python: imported", stripview.__file__, "and wrote and opened", r)
PY
