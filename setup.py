"""Builds the optional libm helper; all other metadata lives in pyproject.toml."""

from setuptools import Extension, setup

# -ffp-contract=off: a * b + c stays two roundings, as in Python and numpy (compilers may
# otherwise fuse it where the target has a multiply-add instruction).
setup(ext_modules=[Extension("neatcomp.operators._libm", ["neatcomp/operators/_libm.c"],
                             extra_compile_args=["-ffp-contract=off"], optional=True)])
