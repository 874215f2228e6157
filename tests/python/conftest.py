"""Shared fixtures of the fmpy checks.

The FMU under test comes from FOILCAT_FMU and the C master from FOILCAT_MASTER
(tests/python/CMakeLists.txt sets both for ctest); run by hand they default to
the build tree: build/FoilingCatamaran.fmu and build/bin/foilcat.
"""

import os
import pathlib
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODEL_IDENTIFIER = "FoilingCatamaran"


def _path_from_env(var, default):
    return pathlib.Path(os.environ.get(var) or default)


@pytest.fixture(scope="session")
def fmu_path():
    path = _path_from_env("FOILCAT_FMU", ROOT / "build" / f"{MODEL_IDENTIFIER}.fmu")
    if not path.is_file():
        pytest.fail(f"FMU not found: {path} (build it with tools/setup.sh)")
    return str(path)


@pytest.fixture(scope="session")
def master_path():
    path = _path_from_env("FOILCAT_MASTER", ROOT / "build" / "bin" / "foilcat")
    if not os.access(path, os.X_OK):
        pytest.fail(f"C master not found: {path} (build it with tools/setup.sh)")
    return str(path)


@pytest.fixture(scope="session")
def unzipped(fmu_path, tmp_path_factory):
    """The FMU extracted once into a temporary folder."""
    d = tmp_path_factory.mktemp("fmu")
    with zipfile.ZipFile(fmu_path) as zf:
        zf.extractall(d)
    return d


@pytest.fixture(scope="session")
def model_description(fmu_path):
    from fmpy import read_model_description

    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def binary_path(unzipped):
    path = unzipped / "binaries" / "linux64" / f"{MODEL_IDENTIFIER}.so"
    if not path.is_file():
        pytest.fail(f"binaries/linux64/{MODEL_IDENTIFIER}.so missing from the FMU")
    return path
