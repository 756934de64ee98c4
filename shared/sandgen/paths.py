"""Locations inside the source tree that the library needs at run time."""

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_MODEL_DIR = REPO_ROOT / "artifacts" / "models" / "f50-cpu"
# the figures of Vlassis et al. (2023), copied from the paper: the targets every comparison uses
PAPER_TABLES = Path(__file__).resolve().parent / "reference" / "f50_paper_tables.json"
# per-grain tables of real sand from The Sand Atlas (CC BY 4.0; see its LICENCE.md)
SAND_ATLAS_DIR = Path(__file__).resolve().parent / "reference" / "sand-atlas"
