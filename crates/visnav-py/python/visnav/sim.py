"""The simulator: a scenario's rendered frames with their exact ground truth."""

from ._visnav import sim as _native

Simulation = _native.Simulation
Frame = _native.Frame
View = _native.View
scenario = _native.scenario

__all__ = ["Simulation", "Frame", "View", "scenario"]
