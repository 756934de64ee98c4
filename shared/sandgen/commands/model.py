"""`sandgen` commands of the model area."""

import typer


def register(app: typer.Typer, bench: typer.Typer) -> None:
    """Add this area's commands to the main app and the bench group."""
