"""Shared test configuration.

Hypothesis runs reproducibly by default (the ``ci`` profile: derandomized, no
example database).  ``pytest --max-examples N`` widens every property test and
the catalog run; ``--hypothesis-seed`` works as usual for a random exploration.
"""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile("ci", derandomize=True, database=None, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow], max_examples=60)
settings.register_profile("broad", database=None, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow], max_examples=500)


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--max-examples", action="store", default=None, type=int,
                     help="hypothesis examples per property test (and per record in catalog runs)")


def pytest_configure(config: pytest.Config) -> None:
    n = config.getoption("--max-examples")
    if n:
        settings.register_profile("cli", parent=settings.get_profile("ci"), derandomize=False, max_examples=n)
        settings.load_profile("cli")
    else:
        settings.load_profile(os.environ.get("HAPTICSYM_HYPOTHESIS_PROFILE", "ci"))


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """The tests that read the shared catalog run carry the ``catalog_run`` marker (``-m 'not slow and not
    catalog_run'`` leaves them out).  Under pytest-xdist (``-n 2 --dist loadgroup``, as in CI) they go to one
    worker, so the catalog is checked once; the rest are spread over both workers."""
    for item in items:
        if "catalog_run" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.catalog_run)
            item.add_marker(pytest.mark.xdist_group("catalog_run"))


@pytest.fixture(autouse=True)
def _private_cache(tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch) -> None:
    """Every test gets an empty cache folder of its own (verdict cache, hypothesis' files): a test never reads
    a verdict another test (or the user's own runs) cached, and never writes into the user's cache folder."""
    monkeypatch.setenv("HAPTICSYM_CACHE_DIR", str(tmp_path_factory.mktemp("cache")))


@pytest.fixture(scope="session")
def max_examples(request: pytest.FixtureRequest) -> int:
    """Random examples per record for the suite's catalog run: 50 by default, to keep the CI within budget
    (``hapticsym check`` itself uses 100; ``pytest --max-examples N`` widens both this and the property tests)."""
    return request.config.getoption("--max-examples") or 50


@pytest.fixture(scope="session")
def catalog_run(max_examples):
    """One full run of the catalog, shared by the tests that read verdicts."""
    from hapticsym.checks import RandomSettings, run_records
    from hapticsym.checks.runner import default_jobs
    from hapticsym.derivations import records

    return run_records(records(), RandomSettings(max_examples=max_examples), default_jobs())
