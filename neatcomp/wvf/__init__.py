"""World value functions: the stored set, tabular Q-learning, deep (torch) learning."""

from neatcomp.wvf.store import WVFFormatError, WVFSet

__all__ = ["WVFSet", "WVFFormatError"]
