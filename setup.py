"""Only for the optional C fast path of the GOOSE codec; everything else is in pyproject.toml.
Where no compiler is available the build skips it and the pure-Python reference codec runs."""

from setuptools import Extension, setup

setup(ext_modules=[Extension("ied._fastgoose", ["ied/_fastgoose.c"], optional=True)])
