#!/usr/bin/env bash
# Regenerate clients/python from the committed openapi.json with openapi-python-client.
# The generator lives in its own environment (.venv/tools/openapi-gen) because it pins older httpx
# and typer than sandgen uses:  python3.11 -m venv .venv/tools/openapi-gen &&
#   .venv/tools/openapi-gen/bin/pip install openapi-python-client==0.29.1
set -euo pipefail
root="$(cd "$(dirname "$0")/../../.." && pwd)"
gen="${OPENAPI_PYTHON_CLIENT:-$root/.venv/tools/openapi-gen/bin/openapi-python-client}"
here="$root/clients/python"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$gen" generate --path "$root/openapi.json" --meta setup --config "$here/codegen/config.yaml" \
  --custom-template-path "$here/codegen/templates" --output-path "$tmp/out" --overwrite
rm -rf "$here/sandgen_client" "$here/setup.py" "$here/README.md" "$here/.gitignore"
cp -r "$tmp/out/sandgen_client" "$tmp/out/setup.py" "$tmp/out/README.md" "$here/"
echo "regenerated $here from openapi.json"
