"""Build the sandgen wheel (cached by a hash of its sources) and install it into fresh virtual environments.

    python scripts/wheel_env.py build            # the wheel's path (built once per state of the sources)
    python scripts/wheel_env.py sizes [--json]   # size and install time of the environment of each extra

The wheel is built the way `python -m build` builds it (an sdist, then the wheel from the unpacked
sdist), without build isolation (the developer environment has setuptools), and kept in
$XDG_CACHE_HOME/sandgen/wheels/<hash>/. Environments get no pip of their own (the calling Python's pip
installs into them) and no byte-code (`--no-compile`); pip's own cache is the usual one.
tests/deploy/test_deploy_wheel.py uses both functions.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: What the build reads (shared/sandgen links in the shipped model and the migrations).
SOURCES = ("pyproject.toml", "README.md", "shared/sandgen", "services")
CACHE = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "sandgen" / "wheels"
KEEP = 8  # cached wheels kept: the newest, and any used within the last hour (another run may be installing it)
KEEP_S = 3600
#: The environments `sizes` measures: label -> extras.
ENVIRONMENTS = {"base": "", "torch": "torch", "service": "service", "deposition": "deposition",
                "all": "torch,service,deposition"}


def _source_files() -> list[Path]:
    files = []
    for top in SOURCES:
        path = ROOT / top
        if path.is_file():
            files.append(path)
            continue
        for folder, dirs, names in os.walk(path, followlinks=True):
            dirs[:] = sorted(d for d in dirs if d != "__pycache__" and not d.endswith(".egg-info"))
            files += [Path(folder) / n for n in sorted(names) if not n.endswith(".pyc")]
    return files


def source_hash() -> str:
    """Hash of the path and content of every file the build reads."""
    digest = hashlib.sha256()
    for path in _source_files():
        digest.update(str(path.relative_to(ROOT)).encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()[:20]


def _run(cmd: list[str], **kwargs) -> subprocess.CompletedProcess:
    proc = subprocess.run(cmd, capture_output=True, text=True, **kwargs)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, cmd))} exited {proc.returncode}:\n{proc.stdout[-4000:]}\n{proc.stderr[-4000:]}")
    return proc


def built_wheel() -> Path:
    """The wheel of the current sources: from the cache, or built (sdist, then wheel) and cached."""
    folder = CACHE / source_hash()
    cached = sorted(folder.glob("sandgen-*.whl"))
    if cached:
        os.utime(folder)  # recently used: not pruned
        return cached[0]
    folder.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="sandgen-build-") as tmp:
        _run([sys.executable, "-m", "build", "--no-isolation", "--outdir", tmp, str(ROOT)])
        (wheel,) = Path(tmp).glob("sandgen-*.whl")
        partial = folder / (wheel.name + ".part")
        shutil.copyfile(wheel, partial)
        os.replace(partial, folder / wheel.name)  # another process sees the whole wheel or none
    _prune()
    return folder / wheel.name


def _prune() -> None:
    entries = []
    for path in CACHE.iterdir():
        try:
            entries.append((path.stat().st_mtime, path))
        except FileNotFoundError:  # pruned by another run meanwhile
            pass
    for mtime, old in sorted(entries, reverse=True)[KEEP:]:
        if time.time() - mtime > KEEP_S:
            shutil.rmtree(old, ignore_errors=True)


def fresh_env(path: Path, wheel: Path, extras: str = "") -> float:
    """Create a virtual environment at `path` and install `wheel` (with `extras`) under the project's
    constraints; returns the seconds the install took (venv creation included)."""
    started = time.perf_counter()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}  # a checkout on the path would look installed
    _run([sys.executable, "-m", "venv", "--without-pip", str(path)], env=env)
    target = f"sandgen[{extras}] @ {wheel.as_uri()}" if extras else str(wheel)
    _run([sys.executable, "-m", "pip", "--python", str(path / "bin" / "python"), "install", "-q", "--no-compile",
          "-c", str(ROOT / "constraints.txt"), target], env=env)
    return time.perf_counter() - started


def tree_bytes(path: Path) -> int:
    """Bytes of the files under `path` (links not followed)."""
    total = 0
    for folder, _, names in os.walk(path):
        for name in names:
            file = Path(folder) / name
            if not file.is_symlink():
                total += file.stat().st_size
    return total


def sizes() -> dict:
    """Size (MB, files as installed) and install time of a fresh environment of each extra."""
    wheel = built_wheel()
    rows = {}
    for label, extras in ENVIRONMENTS.items():
        with tempfile.TemporaryDirectory(prefix="sandgen-env-") as tmp:
            seconds = fresh_env(Path(tmp) / "venv", wheel, extras)
            rows[label] = {"extras": extras, "mb": round(tree_bytes(Path(tmp) / "venv") / 1e6),
                           "install_s": round(seconds, 1)}
    return {"wheel": wheel.name, "wheel_mb": round(wheel.stat().st_size / 1e6, 1), "environments": rows}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("what", choices=["build", "sizes"])
    parser.add_argument("--json", action="store_true", help="Print one JSON document.")
    args = parser.parse_args()
    if args.what == "build":
        print(built_wheel())
        return
    result = sizes()
    if args.json:
        print(json.dumps(result, indent=2))
        return
    print(f"{result['wheel']}: {result['wheel_mb']} MB")
    for label, row in result["environments"].items():
        print(f"{label:<11} {row['mb']:>6} MB  install {row['install_s']:>6.1f} s")


if __name__ == "__main__":
    main()
