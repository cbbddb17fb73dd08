"""Image files decoded as the visnav command line decodes them."""

from ._visnav import image as _native

load_gray = _native.load_gray

__all__ = ["load_gray"]
