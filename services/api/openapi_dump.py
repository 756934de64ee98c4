"""Write the app's OpenAPI document: `python -m services.api.openapi_dump openapi.json`."""

from __future__ import annotations

import json
import sys
from pathlib import Path


def openapi_document() -> dict:
    """The OpenAPI document of the app (embedded settings; the schema does not depend on the mode)."""
    from sandgen.config import Settings
    from services.api.app import create_app

    return create_app(Settings(database_url="sqlite://", celery_broker_url=None)).openapi()


def render() -> str:
    """The committed form: sorted keys, two-space indent, trailing newline."""
    return json.dumps(openapi_document(), indent=2, sort_keys=True) + "\n"


def main(argv: list[str]) -> None:
    out = Path(argv[0]) if argv else Path("openapi.json")
    out.write_text(render())
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1:])
