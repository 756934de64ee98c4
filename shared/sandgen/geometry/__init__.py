"""Grain geometry: template sphere, minimum sphere, metrics, statistics, meshing, mesh I/O."""
