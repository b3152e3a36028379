"""Thin DVC stage scripts: read params, call neatcomp, write outputs (see stages.paths)."""
