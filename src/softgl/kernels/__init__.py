"""softgl's numba kernels. Before any of them is decorated, :mod:`.cache` decides where numba
caches them (a writable directory even when the package is installed read-only) and installs
the one-line notice printed while they compile."""
from . import cache as _cache

_cache.configure()
