"""vibcli: natural frequencies, mode shapes and responses of lumped spring–mass systems.

The numerical core (model, modal analysis) knows nothing of the command line;
``vibcli.cli`` only parses options and formats what the core returns.
"""

from ._errors import InputError, ModelError, VibError
from ._loader import load_system, system_from_text
from ._modal import ModalResult, modal_analysis, normalize_shapes
from ._model import Spring, System, chain_system, default_system, matrix_system, network_system

__version__ = "0.1.0"

__all__ = [
    "__version__",
    "VibError",
    "ModelError",
    "InputError",
    "Spring",
    "System",
    "network_system",
    "matrix_system",
    "chain_system",
    "default_system",
    "load_system",
    "system_from_text",
    "ModalResult",
    "modal_analysis",
    "normalize_shapes",
]
