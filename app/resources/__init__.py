"""Files shipped with the application: the vendor's Parameter.ini, translations, icons, samples."""

from importlib.resources import files
from importlib.resources.abc import Traversable


def resource(name: str) -> Traversable:
    """A shipped file by its path below this folder, readable in a source tree, a wheel or a frozen app."""
    return files(__name__).joinpath(name)


def vendor_parameter_ini() -> bytes:
    """The vendor's example Parameter.ini, as bytes on disk (GBK, CR LF, with its FILE=INI header)."""
    return resource("Parameter.ini").read_bytes()
