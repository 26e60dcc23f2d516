"""The module imports from an installed prefix, in a fresh process, as README says."""

import os
import subprocess
import sys


def test_import_from_an_installed_prefix(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", os.environ["CTRLBENCH_BUILD_DIR"], "--prefix",
                    str(prefix)], check=True, stdout=subprocess.DEVNULL)
    package_dir = prefix / os.environ["CTRLBENCH_PYTHON_INSTALL_DIR"]
    assert (package_dir / "ctrlbench" / "__init__.py").is_file()
    environment = {key: value for key, value in os.environ.items() if key != "PYTHONPATH"}
    environment["PYTHONPATH"] = str(package_dir)
    program = ("import ctrlbench, sys\n"
               "run = ctrlbench.simulate('aptbc', {'Ts': 5, 'kappa': 0.4}, horizon=2)\n"
               "print(ctrlbench.__file__)\n"
               "print(run.status, run.q.shape)\n")
    out = subprocess.run([sys.executable, "-c", program], env=environment, cwd=tmp_path,
                         check=True, capture_output=True, text=True).stdout.splitlines()
    assert out[0].startswith(str(package_dir))
    assert out[1] == "ok (2001, 2)"
