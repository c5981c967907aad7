"""The SCL tests' fixtures (tests/scl/conftest.py), for `ied scl`'s command tests here."""

from tests.scl.conftest import run_cli, scl_dir, xsd_dir  # noqa: F401
