#!/usr/bin/env python3
"""Validates every message of a recorded `planner run` (MCAP) against its channel's JSON Schema.

Written independently of the Rust recorder: it reads the file with the `mcap` package, checks
that each channel declares a `jsonschema` schema and `json` messages, validates every message
with `jsonschema`, and checks that the Foxglove channels a 3D scene needs are present.

Usage: validate_run.py RUN.mcap [RUN.mcap ...]
"""

import json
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
REQUIRED_ATTACHMENTS = {"problem.pddl", "domain.pddl", "plan.txt"}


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
        names = {a.name for a in make_reader(f).iter_attachments()}
        for name in REQUIRED_ATTACHMENTS - names:
            errors.append(f"{path}: attachment {name} missing")
    for topic in REQUIRED_TOPICS:
        if counts.get(topic, 0) == 0:
            errors.append(f"{path}: no message on {topic}")
    return errors, counts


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
