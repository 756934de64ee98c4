"""Data files the library needs at run time, found inside the installed package (importlib.resources).

Two folders of the package are links to folders kept at the top of the repository, where training
and `alembic revision` write: `sandgen/models` -> artifacts/models (the shipped model, f50-cpu) and
`sandgen/catalog/migrations` -> migrations. The build copies their files into the wheel, so a
checkout and an installed wheel find them the same way.
"""

from importlib.resources import files
from pathlib import Path


def package_path(*parts: str) -> Path:
    """The file or folder `parts` inside the sandgen package, as a file-system path."""
    return Path(str(files("sandgen").joinpath(*parts)))


#: Folder of the models shipped with the package; its sub-folders are model directories.
SHIPPED_MODELS_DIR = package_path("models")
DEFAULT_MODEL_DIR = SHIPPED_MODELS_DIR / "f50-cpu"
#: The catalog's Alembic migrations (env.py, versions/).
MIGRATIONS_DIR = package_path("catalog", "migrations")
#: The figures of Vlassis et al. (2023), copied from the paper: the targets every comparison uses.
PAPER_TABLES = package_path("reference", "f50_paper_tables.json")
#: Per-grain tables of real sand from The Sand Atlas (CC BY 4.0; see its LICENCE.md).
SAND_ATLAS_DIR = package_path("reference", "sand-atlas")
