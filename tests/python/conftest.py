# Shared paths for the Python tests: the source tree, the eomc command (CTest sets EOMC_EXE and
# EOMC_SOURCE_DIR; PYTHONPATH holds build/python with the eomc package and the tractor module), and
# the command run as the independent face of the library the package stands on.
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("EOMC_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EOMC_EXE = os.environ.get("EOMC_EXE", str(SOURCE / "build" / "generator" / "eomc"))
TRACTOR = str(SOURCE / "models" / "tractor.toml")
BUMP = str(SOURCE / "models" / "tractor" / "bump.toml")
QUARTER_CAR = str(SOURCE / "tests" / "data" / "models" / "quarter_car.toml")
QUARTER_CAR_LIFTOFF = str(SOURCE / "tests" / "data" / "models" / "quarter_car_liftoff.toml")
QUARTER_CAR_STEP = str(SOURCE / "tests" / "data" / "models" / "quarter_car_step.toml")


@pytest.fixture(scope="session")
def paths():
    return {"source": SOURCE, "eomc": EOMC_EXE, "tractor": TRACTOR, "bump": BUMP, "quarter_car": QUARTER_CAR,
            "quarter_car_liftoff": QUARTER_CAR_LIFTOFF, "quarter_car_step": QUARTER_CAR_STEP}


@pytest.fixture(scope="session")
def command(paths):
    """Runs the eomc command (the independent face of the same library) and returns its stdout."""
    def run(*args, cwd=None):
        r = subprocess.run([paths["eomc"], *map(str, args)], capture_output=True, text=True, cwd=cwd or paths["source"])
        assert r.returncode == 0, f"eomc {' '.join(map(str, args))}: exit code {r.returncode}\n{r.stderr}"
        return r.stdout
    return run
