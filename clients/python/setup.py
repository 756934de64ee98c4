import pathlib

from setuptools import find_packages, setup

here = pathlib.Path(__file__).parent.resolve()
long_description = (here / "README.md").read_text(encoding="utf-8")

# httpx has no upper bound here: sandgen runs (and tests this client) with httpx 0.29.
setup(
    name="sandgen-client",
    version="0.1.0",
    description="A client library for accessing sandgen",
    long_description=long_description,
    long_description_content_type="text/markdown",
    packages=find_packages(exclude=["codegen"]),
    python_requires=">=3.11, <4",
    install_requires=["httpx >= 0.23.1", "attrs >= 22.2.0", "python-dateutil >= 2.8"],
    package_data={"sandgen_client": ["py.typed"]},
)
