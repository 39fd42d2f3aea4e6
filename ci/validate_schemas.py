#!/usr/bin/env python3
"""Validates the shipped YAML files against the JSON Schemas in docs/schema/ with the Python
`jsonschema` and `ruamel.yaml` packages, written independently of the Rust loaders: every shipped
scene, skills.yaml, perception.yaml, robot.yaml and teaching file (and the tutorial's) must validate, and a copy with an unknown key or a wrong type must not.

Usage: validate_schemas.py   (from the repository root)
"""

import copy
import json
import pathlib
import sys

import jsonschema
from ruamel.yaml import YAML

ROOT = pathlib.Path(__file__).resolve().parent.parent


def schema(kind):
    return json.loads((ROOT / "docs" / "schema" / f"{kind}.schema.json").read_text(encoding="utf-8"))


def files(kind):
    domains = ROOT / "domains"
    if kind == "teach":
        return sorted(domains.glob("*/demos/*/teach.yaml")) + sorted(
            (ROOT / "docs" / "tutorial").glob("*/demos/*/teach.yaml")
        )
    tutorials = [ROOT / "docs" / "tutorial" / t / f"{kind}.yaml" for t in ["cup", "place"]]
    tutorials = [t for t in tutorials if t.exists()]
    own_scenes = sorted(domains.glob("*/*.scene.yaml")) if kind == "scene" else []
    return sorted(domains.glob(f"*/{kind}.yaml")) + own_scenes + tutorials


# YAML 1.2, as the Rust loaders read it (PyYAML's 1.1 would read the key `on:` as true).
YAML_1_2 = YAML(typ="safe", pure=True)


def main():
    failures = []
    checked = 0
    for kind in ["scene", "skills", "perception", "teach", "robot"]:
        validator = jsonschema.Draft202012Validator(schema(kind))
        for path in files(kind):
            document = YAML_1_2.load(path.read_text(encoding="utf-8"))
            for error in validator.iter_errors(document):
                failures.append(f"{path.relative_to(ROOT)}: {error.json_path}: {error.message}")
            # What the loaders refuse, the schema must refuse too.
            unknown = copy.deepcopy(document)
            unknown["no_such_key"] = 1
            wrong = copy.deepcopy(document)
            if kind == "scene":
                wrong["time_step"] = "fast"
            elif kind == "skills":
                wrong["actions"] = ["not", "a", "mapping"]
            elif kind == "teach":
                wrong["moves"] = [{"to": [0, 0, "high"]}]
            elif kind == "robot":
                wrong["end_effector"] = {"type": "geometry_msgs/msg/PointStamped"}
            else:
                wrong["predicates"] = {"in": {"rule": "no-such-rule"}}
            for name, bad in [("an unknown key", unknown), ("a wrong type", wrong)]:
                if validator.is_valid(bad):
                    failures.append(f"{path.relative_to(ROOT)} with {name} validates")
            checked += 1
    if failures:
        print("schema check failed:", *failures, sep="\n  ")
        return 1
    print(f"{checked} shipped files validate against docs/schema/, and their broken copies do not")
    return 0


if __name__ == "__main__":
    sys.exit(main())
