"""Composition operators: fixed Boolean algebra, smooth approximations, NEAT genomes."""

from neatcomp.operators.fixed import FIXED, fixed_and, fixed_not, fixed_operator, fixed_or

__all__ = ["FIXED", "fixed_and", "fixed_or", "fixed_not", "fixed_operator"]
