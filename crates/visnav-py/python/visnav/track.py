"""Normalized cross-correlation (cv2.TM_CCOEFF_NORMED) and the target tracker."""

from ._visnav import track as _native

TargetState = _native.TargetState
Tracker = _native.Tracker
match_template = _native.match_template

__all__ = ["TargetState", "Tracker", "match_template"]
