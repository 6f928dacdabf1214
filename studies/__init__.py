"""Simulation 4 report studies through vehicle.fmu (fmpy + Dask). Run: python -m studies."""
