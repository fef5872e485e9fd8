"""softgl subcommands that live outside :mod:`softgl.cli`; importing this package
registers them (``gallery``, ``animate``, ``run``, ``warmup``) with :func:`softgl.cli.command`."""
from . import animate, gallery, run, warmup  # noqa: F401  (registration happens at import)
