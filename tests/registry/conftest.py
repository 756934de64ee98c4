"""A models folder of two tiny models, `alpha` (the default, with a report card) and `beta` (none).

Both are copies of the session's tiny model; beta's card carries another version, so the grains of
each are told apart by their model_version.
"""

import json
import shutil
import struct
import zlib

import pytest

from sandgen.catalog.db import engine_for, upgrade
from sandgen.config import Settings
from sandgen.model.card import update_card

ALPHA, BETA = "alpha", "beta"


def tiny_png() -> bytes:
    """A valid 1x1 grey PNG."""
    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"\x00\x80")) + chunk(b"IEND", b""))


def report(version: str) -> dict:
    """A report card as sandgen.runtime.report_card writes it (two seeds, the second failing its C2ST)."""
    def seed(s, ks_c, acc, passed):
        return {"seed": s, "checks": {
            "n_generated": 64, "n_reference": 48, "passed": passed, "failing": [] if passed else ["C2ST"],
            "ks": {"D": {"statistic": 0.05, "bound": 0.2, "passed": True},
                   "C": {"statistic": ks_c, "bound": 0.2, "passed": True}},
            "c2st": {"accuracy": acc, "bound": 0.6, "passed": passed}}}

    return {"model_version": version, "n": 64, "backend": "onnx", "sampler": "ddim", "steps": 10, "passed": False,
            "seeds": [seed(1, 0.11, 0.52, True), seed(2, 0.07, 0.64, False)], "decoder": {"passed": True},
            "plots": {"gradation": "plots/gradation.png"}, "plots_seed": 1, "n_reference": 48}


@pytest.fixture(scope="session")
def plot_png() -> bytes:
    return tiny_png()


@pytest.fixture(scope="session")
def models_folder(tiny_model_dir, tmp_path_factory):
    """(folder, {name: version}) of the two models."""
    folder = tmp_path_factory.mktemp("models") / "models"
    versions = {}
    for name in (ALPHA, BETA):
        shutil.copytree(tiny_model_dir, folder / name)
        versions[name] = update_card(folder / name, version=f"tiny-{name}", sand=f"{name}-sand")["version"]
    alpha = folder / ALPHA
    (alpha / "report.json").write_text(json.dumps(report(versions[ALPHA])))
    (alpha / "report.md").write_text("# Report card: alpha\n\n![gradation](plots/gradation.png)\n")
    (alpha / "plots").mkdir()
    (alpha / "plots" / "gradation.png").write_bytes(tiny_png())
    (alpha / "plots" / "notes.txt").write_text("not a plot")
    (alpha / "fit.json").write_text(json.dumps({"settings": {"source": "data/alpha-scans.zip"},
                                                "done": {"import": {"grains": 48}}}))
    (folder / "not-a-model").mkdir()
    return folder, versions


@pytest.fixture
def registry_settings(tmp_path, models_folder):
    folder, _ = models_folder
    settings = Settings(database_url=f"sqlite:///{tmp_path / 'c.sqlite'}", celery_broker_url=None,
                        sandgen_data_dir=tmp_path, sandgen_embedded_worker=False,
                        sandgen_model_dir=folder / ALPHA, sandgen_models_dir=folder, sandgen_batch_size=4)
    upgrade(settings.catalog_url)
    yield settings
    engine_for(settings.catalog_url).dispose()
