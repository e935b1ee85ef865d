#!/usr/bin/env python3
"""Validates JSON documents against a JSON Schema (2020-12) with the
python3-jsonschema package; prints "<file> valid" or "<file> invalid" per
document. Used by the schema agreement test to check that the committed
schema and the C++ reader accept the same documents."""
import json
import sys

import jsonschema


def main() -> int:
    schema_path, *documents = sys.argv[1:]
    with open(schema_path, encoding="utf-8") as f:
        schema = json.load(f)
    validator_class = jsonschema.validators.validator_for(schema)
    validator_class.check_schema(schema)
    validator = validator_class(schema)
    for path in documents:
        with open(path, encoding="utf-8") as f:
            document = json.load(f)
        print(path, "valid" if validator.is_valid(document) else "invalid")
    return 0


if __name__ == "__main__":
    sys.exit(main())
