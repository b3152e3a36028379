"""Operators across environments (thesis §5.4, spec S10).

A learned operator is a pointwise map of Q-values, so it applies unchanged in any
environment (the thesis' zero-shot transfer). Four Rooms and Boxman values live on
different scales, though: the extended-reward penalty r̄_min (spec S3) is -228 on 9x9 Four
Rooms and -29.4 in Boxman. :func:`rescaled` is the clearly labelled
variant that first maps the target environment's values onto the source's scale by the
affine map sending [r̄_min, r_desired] of one onto the other's; it needs no sample of the
target environment, only its reward constants.
"""

from __future__ import annotations

import numpy as np

from neatcomp.mdp import TabularModel


def value_range(model: TabularModel, rbar_min: float | None = None) -> tuple[float, float]:
    """(lowest, highest) WVF value of an environment from its rewards alone: the
    extended-reward penalty and the desired reward."""
    lo = model.default_rbar_min() if rbar_min is None else float(rbar_min)
    return lo, float(model.desired_reward)


def rescaled(operator, source: tuple[float, float], target: tuple[float, float]):
    """``operator`` (learned on values in ``source``) applied to values in ``target``:
    inputs mapped affinely target -> source, the output mapped back source -> target."""
    (s_lo, s_hi), (t_lo, t_hi) = source, target
    if not (s_hi > s_lo and t_hi > t_lo):
        raise ValueError(f"value ranges must have low < high, got {source} and {target}")
    scale = (s_hi - s_lo) / (t_hi - t_lo)

    def op(*args):
        mapped = [s_lo + (np.asarray(a) - t_lo) * scale for a in args]
        return t_lo + (np.asarray(operator(*mapped)) - s_lo) / scale

    return op
