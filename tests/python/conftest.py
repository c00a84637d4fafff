"""Shared fixtures of the Python module's tests (ctest runs them with
PYTHONPATH=build/<preset>/python and FLEXGRAPH_CLI set)."""

import os
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def repo():
    return REPO


@pytest.fixture
def cli():
    path = os.environ.get("FLEXGRAPH_CLI")
    if not path:
        pytest.skip("FLEXGRAPH_CLI is not set (ctest sets it)")
    return path
