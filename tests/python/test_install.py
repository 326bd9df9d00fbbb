"""`cmake --install` puts the package under <prefix>/<GARCIA_PYTHON_INSTALL_DIR>/garcia_arena,
and the installed copy works on its own (plugins too: their worker is installed beside the
module). No sockets."""

import json
import os
import subprocess
import sys

import numpy as np

import garcia_arena as ga

PLUGIN = os.environ.get("GARCIA_EXAMPLE_PLUGIN", "")


def test_plugins_run_in_their_worker_from_python():
    names = [a["name"] for a in ga.list_allocators(plugins=[PLUGIN])]
    plugin = [a for a in ga.list_allocators(plugins=[PLUGIN]) if a["source"] == PLUGIN]
    assert len(plugin) == 1 and plugin[0]["name"] in names
    got = ga.allocate(plugin[0]["name"], np.array([[1.0, 9.0], [9.0, 1.0]]), plugins=[PLUGIN])
    assert got["assignment"] == [0, 1] and got["valid"] is True


def test_cmake_install_installs_a_working_package(tmp_path):
    build = os.environ["GARCIA_BINARY_DIR"]
    prefix = tmp_path / "prefix"
    p = subprocess.run(["cmake", "--install", build, "--prefix", str(prefix)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stdout + p.stderr
    site = prefix / os.environ["GARCIA_PYTHON_INSTALL_DIR"]
    files = sorted(os.listdir(site / "garcia_arena"))
    assert "__init__.py" in files and "garcia-plugin-worker" in files
    assert any(f.startswith("_core.") and f.endswith(".so") for f in files), files
    code = (
        "import json, garcia_arena as ga, numpy as np\n"
        "a = ga.allocate('hungarian', np.array([[3.0, 1.0], [1.0, 3.0]]), tiebreak=False)\n"
        f"p = [x['name'] for x in ga.list_allocators(plugins=[{PLUGIN!r}])][-1]\n"
        f"b = ga.allocate(p, np.array([[3.0, 1.0], [1.0, 3.0]]), plugins=[{PLUGIN!r}])\n"
        "print(json.dumps([ga.__file__, a['assignment'], b['assignment']]))\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    where, a, b = json.loads(out.stdout)
    assert where.startswith(str(site))
    assert a == [1, 0] and b == [1, 0]
