"""Airship landing by differential transformations: DT engine, control synthesis, nodes."""

__version__ = "0.1.0"
