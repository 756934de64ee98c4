"""Locations inside the source tree that the library needs at run time."""

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_MODEL_DIR = REPO_ROOT / "artifacts" / "models" / "f50-cpu"
PAPER_TABLES = REPO_ROOT.parent / "shared" / "reference" / "f50_paper_tables.json"
