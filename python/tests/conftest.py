# Shared by the module's tests: the repository's data and the command line built beside the module
# (ctest sets CODRIVE_BINARY), to check the module against the command it mirrors.
import os
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def repo():
    return REPO


@pytest.fixture
def codrive_binary():
    path = os.environ.get("CODRIVE_BINARY")
    if not path:
        pytest.skip("CODRIVE_BINARY not set (ctest sets it)")
    return path
