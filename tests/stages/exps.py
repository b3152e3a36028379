"""What `dvc exp show --json` says of a baseline's experiments, for the tests that compare them."""

import json


def experiments(show_json: str) -> dict:
    """Each experiment by name: its params and metrics as `dvc exp show --json` has them."""
    found = {}
    for row in json.loads(show_json):
        for exp in row.get("experiments") or []:
            data = exp["revs"][0]["data"]
            found[exp["name"]] = {
                "params": {k: v["data"] for k, v in data["params"].items()},
                "metrics": {k: v["data"] for k, v in data["metrics"].items()}}
    return found
