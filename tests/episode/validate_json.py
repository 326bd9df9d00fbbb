#!/usr/bin/env python3
"""Validate a JSON document against one of the project's schemas (schemas/*.schema.json).

usage: validate_json.py SCHEMA_DIR SCHEMA_NAME DOCUMENT.json
Exit 0 when valid; 1 with every violation printed when not; 2 on usage or I/O errors.
Cross-schema $refs (result -> scenario) resolve inside SCHEMA_DIR. Works with python3-jsonschema
4.10 (Debian 12, RefResolver) and with newer releases (the referencing package).
"""
import json
import pathlib
import sys

import jsonschema


def main() -> int:
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    schema_dir = pathlib.Path(sys.argv[1])
    schemas = {}
    for path in sorted(schema_dir.glob("*.schema.json")):
        schemas[path.name] = json.loads(path.read_text())
    if sys.argv[2] not in schemas:
        print(f"no schema {sys.argv[2]} in {schema_dir}", file=sys.stderr)
        return 2
    schema = schemas[sys.argv[2]]
    document = json.loads(pathlib.Path(sys.argv[3]).read_text())
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    try:
        from referencing import Registry, Resource  # jsonschema >= 4.18

        registry = Registry()
        for name, s in schemas.items():
            resource = Resource.from_contents(s)
            registry = registry.with_resource(s["$id"], resource).with_resource(name, resource)
        validator = cls(schema, registry=registry)
    except ImportError:
        store = {}
        for name, s in schemas.items():
            store[s["$id"]] = s
        resolver = jsonschema.RefResolver.from_schema(schema, store=store)
        validator = cls(schema, resolver=resolver)
    errors = sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))
    for e in errors:
        where = "/".join(str(p) for p in e.absolute_path) or "(top)"
        print(f"{sys.argv[3]}: {where}: {e.message}")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
