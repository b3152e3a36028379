"""Builds the optional libm helper; all other metadata lives in pyproject.toml."""

from setuptools import Extension, setup

setup(ext_modules=[Extension("neatcomp.operators._libm", ["neatcomp/operators/_libm.c"],
                             optional=True)])
