"""Reference grain sets: the grain-folder format, the synthetic F50-like generator, the mesh importer."""
