#!/usr/bin/env python3
"""Validates every message of a recorded `planner run` (MCAP) against its channel's JSON Schema.

Written independently of the Rust recorder: it reads the file with the `mcap` package, checks
that each channel declares a `jsonschema` schema and `json` messages, validates every message
with `jsonschema`, and checks that the Foxglove channels a 3D scene needs are present.

Usage: validate_run.py RUN.mcap [RUN.mcap ...]
"""

import json
import re
import sys

import jsonschema
from mcap.reader import make_reader

REQUIRED_TOPICS = {
    "/tf": "foxglove.FrameTransforms",
    "/scene": "foxglove.SceneUpdate",
    "/log": "foxglove.Log",
    "/is2l/facts": "is2l.Facts",
    "/is2l/plan": "is2l.Plan",
    "/is2l/movement": "is2l.Movement",
}
# Domain and problem ride along by their real format; the plan with its cost line.
MEDIA_TYPES = {".pddl": "text/x-pddl", ".yaml": "application/yaml"}
COST_LINE = re.compile(r"^; cost = \d+ \((unit|general) cost\)$")


def validate(path):
    errors = []
    counts = {}
    validators = {}
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        if summary is None:
            return [f"{path}: no summary section"], counts
        channels = {c.topic: c for c in summary.channels.values()}
        for topic, schema_name in REQUIRED_TOPICS.items():
            channel = channels.get(topic)
            if channel is None:
                errors.append(f"{path}: channel {topic} missing")
                continue
            schema = summary.schemas.get(channel.schema_id)
            if schema is None or schema.name != schema_name:
                errors.append(f"{path}: {topic} should carry {schema_name}")
        for schema_id, schema in summary.schemas.items():
            if schema.encoding != "jsonschema":
                errors.append(f"{path}: schema {schema.name} is {schema.encoding}, not jsonschema")
                continue
            document = json.loads(schema.data)
            jsonschema.Draft202012Validator.check_schema(document)
            validators[schema_id] = jsonschema.Draft202012Validator(document)
        for schema, channel, message in reader.iter_messages():
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            if channel.message_encoding != "json":
                errors.append(f"{path}: {channel.topic} encodes {channel.message_encoding}")
                continue
            try:
                data = json.loads(message.data)
            except ValueError as e:
                errors.append(f"{path}: {channel.topic} message {message.sequence}: not JSON: {e}")
                continue
            for error in validators[schema.id].iter_errors(data):
                where = "/".join(str(p) for p in error.absolute_path)
                errors.append(
                    f"{path}: {channel.topic} message {message.sequence} at /{where}: {error.message}"
                )
                break
        f.seek(0)
        attachments = {a.name: a for a in make_reader(f).iter_attachments()}
        errors.extend(check_attachments(path, attachments))
    for topic in REQUIRED_TOPICS:
        if counts.get(topic, 0) == 0:
            errors.append(f"{path}: no message on {topic}")
    return errors, counts


def check_attachments(path, attachments):
    """The problem (and the domain, unless the problem holds it) under their format's name and
    media type, and a plan whose last line states its cost."""
    errors = []
    for role in ("problem", "domain"):
        found = [n for n in attachments if n.startswith(role + ".")]
        if not found:
            if role == "problem":
                errors.append(f"{path}: attachment problem.pddl or problem.yaml missing")
            continue
        for name in found:
            suffix = name[len(role):]
            expected = MEDIA_TYPES.get(suffix)
            if expected is None:
                errors.append(f"{path}: attachment {name}: unknown format")
            elif attachments[name].media_type != expected:
                errors.append(
                    f"{path}: attachment {name} is {attachments[name].media_type}, not {expected}"
                )
    plan = attachments.get("plan.txt")
    if plan is None:
        errors.append(f"{path}: attachment plan.txt missing")
    else:
        lines = plan.data.decode("utf-8").splitlines()
        steps = [l for l in lines if l.startswith("(")]
        if not lines or not COST_LINE.match(lines[-1]):
            errors.append(f"{path}: plan.txt does not end with its cost line")
        elif "unit cost" in lines[-1] and int(lines[-1].split()[3]) != len(steps):
            errors.append(f"{path}: plan.txt's unit cost differs from its {len(steps)} steps")
    return errors


def main(paths):
    if not paths:
        print(__doc__, file=sys.stderr)
        return 2
    failed = False
    for path in paths:
        errors, counts = validate(path)
        total = sum(counts.values())
        for e in errors[:50]:
            print(e, file=sys.stderr)
        if errors:
            failed = True
            print(f"{path}: {len(errors)} problem(s) in {total} messages", file=sys.stderr)
        else:
            topics = ", ".join(f"{t} {n}" for t, n in sorted(counts.items()))
            print(f"{path}: {total} messages valid ({topics})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
