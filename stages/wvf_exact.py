"""Stage wvf_exact@ENV: the optimal WVF set of an env config by value iteration."""

from __future__ import annotations

from neatcomp.envs import make_env
from neatcomp.wvf import WVFSet
from neatcomp.wvf.protocol import exact_set
from stages.common import main
from stages.paths import exact_wvf_path


def run(params, env: str) -> WVFSet:
    wvf = exact_set(make_env(params.env_config(env)))
    wvf.save(exact_wvf_path(env))
    return wvf


if __name__ == "__main__":
    main(run, env=str)
