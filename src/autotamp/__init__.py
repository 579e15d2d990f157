"""autotamp: natural-language robot tasks to verified, collision-free, timed trajectories via STL."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("autotamp")
except PackageNotFoundError:  # pragma: no cover - running from a source tree
    __version__ = "0.0.0"

__all__ = ["__version__"]
