"""The `sandgen` command line: one module per area, each registering its commands."""
