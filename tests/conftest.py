"""pytest configuration shared by every suite.

Tests marked ``slow`` run only with ``--slow`` (or SAFE_TELEOP_SLOW=1); scripts/test.sh runs
them in CI when they fit the time budget.
"""

import os

import pytest


def pytest_addoption(parser):
    parser.addoption("--slow", action="store_true", default=False, help="run slow tests too")


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: a long test, run with --slow")


def pytest_collection_modifyitems(config, items):
    if config.getoption("--slow") or os.environ.get("SAFE_TELEOP_SLOW") == "1":
        return
    skip = pytest.mark.skip(reason="slow test: run with --slow")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)
