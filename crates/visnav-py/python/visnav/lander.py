"""The lander's rover localization: LED detection on an on/off pair and the stereo LED-line fix."""

from ._visnav import lander as _native

LedBlob = _native.LedBlob
LedDetector = _native.LedDetector
LineFix = _native.LineFix
Localizer = _native.Localizer
detect_leds = _native.detect_leds

__all__ = ["LedBlob", "LedDetector", "LineFix", "Localizer", "detect_leds"]
