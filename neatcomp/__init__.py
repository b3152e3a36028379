"""neatcomp: fixed, approximate and NEAT-learned Boolean composition of world value functions.

Importing the package registers its gymnasium environments (spec S13).
"""

from neatcomp.envs import register_envs

register_envs()

__version__ = "0.1.0"
