"""Write params.yaml from the Hydra profiles: ``python -m stages.compose [profile=smoke]
[key=value ...]``.

DVC does the same for ``dvc exp run -S ...`` (hydra enabled); this helper serves
``dvc repro`` of a non-default profile and the test that params.yaml is the default one.
The composed params are validated before anything is written: a bad override or an unknown
profile stops it with one line and exit status 2.
"""

from __future__ import annotations

import sys
from pathlib import Path

import yaml

CONF = Path("conf")


def profiles(conf_dir: Path = CONF) -> list[str]:
    return sorted(p.stem for p in (Path(conf_dir) / "profile").glob("*.yaml"))


def compose(overrides: list[str], conf_dir: Path = CONF) -> dict:
    from hydra import compose as hydra_compose
    from hydra import initialize_config_dir
    from hydra.errors import HydraException
    from omegaconf import OmegaConf
    from omegaconf.errors import OmegaConfBaseException

    from neatcomp.config import ParamsError

    for o in overrides:
        name, _, value = o.partition("=")
        if name.lstrip("+~") == "profile" and value not in profiles(conf_dir):
            raise ParamsError(f"profile: got {value!r}; allowed: one of {profiles(conf_dir)}")
    try:
        with initialize_config_dir(str(Path(conf_dir).resolve()), version_base=None):
            cfg = hydra_compose(config_name="config", overrides=overrides)
    except (HydraException, OmegaConfBaseException) as err:
        first = str(err).strip().splitlines()[0]
        raise ParamsError(f"overrides {overrides}: {first}") from err
    return OmegaConf.to_container(cfg)


def params_text(params: dict) -> str:
    """params.yaml's text for composed ``params``, validated first (ParamsError)."""
    from neatcomp.config import validate_params

    validate_params(params)
    return yaml.safe_dump(params, sort_keys=False, default_flow_style=None, width=100)


def main(argv=None) -> int:
    from neatcomp.config import ParamsError
    from neatcomp.io import write_atomic

    argv = sys.argv[1:] if argv is None else argv
    try:
        text = params_text(compose(argv))
    except ParamsError as err:
        print(f"params error: {err}", file=sys.stderr)
        return 2
    write_atomic(Path("params.yaml"), text.encode())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
