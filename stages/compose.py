"""Write params.yaml from the Hydra profiles: ``python -m stages.compose profile=smoke``.

DVC does the same for ``dvc exp run -S ...`` (hydra enabled); this helper serves
``dvc repro`` of a non-default profile and the test that params.yaml is the default one.
"""

from __future__ import annotations

import sys
from pathlib import Path

import yaml


def compose(overrides: list[str], conf_dir: Path = Path("conf")) -> dict:
    from hydra import compose as hydra_compose
    from hydra import initialize_config_dir
    from omegaconf import OmegaConf

    with initialize_config_dir(str(Path(conf_dir).resolve()), version_base=None):
        cfg = hydra_compose(config_name="config", overrides=overrides)
    return OmegaConf.to_container(cfg)


def main():
    from neatcomp.io import write_atomic

    params = compose(sys.argv[1:])
    text = yaml.safe_dump(params, sort_keys=False, default_flow_style=None, width=100)
    write_atomic(Path("params.yaml"), text.encode())


if __name__ == "__main__":
    main()
