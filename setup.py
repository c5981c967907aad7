"""Only for the optional C accelerator (ied/_fastgoose.c: the GOOSE and SV codecs, supervision,
a relay's at-rest sample, the receive ring and batch sends); everything else is in
pyproject.toml. Where no compiler is available the build skips it and the Python reference
runs (ied/_accel.py)."""

from setuptools import Extension, setup

setup(ext_modules=[Extension("ied._fastgoose", ["ied/_fastgoose.c"], optional=True)])
