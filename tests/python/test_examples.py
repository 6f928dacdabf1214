"""The examples shown in the README and the FMU's documentation run and print the right numbers."""
import os
import pathlib
import re
import subprocess
import sys

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "python" / "examples"


def run_example(name, fmu_path):
    result = subprocess.run([sys.executable, str(EXAMPLES / name)], capture_output=True, text=True,
                            env={**os.environ, "VEHICLE_FMU": str(fmu_path)}, timeout=300)
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_model_exchange_example(fmu_path):
    out = run_example("model_exchange.py", fmu_path)
    peak = float(re.search(r"peak \|r\| = ([0-9.]+)", out).group(1))
    assert 0.05 < peak < 1.0


def test_rollout_example_branches_from_one_state(fmu_path):
    out = run_example("rollout.py", fmu_path)
    values = [float(x) for x in re.search(r"\[(.*)\]", out).group(1).split(",")]
    assert values[0] < values[1] < values[2], "steering more to the right moves the car more to the right (SAE y)"
    assert int(re.search(r"serialized FMU state: (\d+) bytes", out).group(1)) > 100


def test_linearisation_example_gives_the_reports_eigenvalues(fmu_path):
    out = run_example("linearise.py", fmu_path)
    eig = re.search(r"eigenvalues: \[(.*)\]", out).group(1)
    values = [complex(x.replace(" ", "")) for x in re.findall(r"[-+0-9.e]+[-+][0-9.e]+j", eig)]
    assert sorted(v.imag for v in values) == pytest.approx([-3.320480, 3.320480], rel=1e-6)
    assert all(v.real == pytest.approx(-8.676025, rel=1e-6) for v in values)
