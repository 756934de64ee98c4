"""Discrete-element exports: multi-sphere clumps of grains and the input decks of DEM codes
(LAMMPS, LIGGGHTS, YADE, a plain CSV of spheres)."""
