"""tilldyn: start, work and stop of agricultural tillage aggregates.

The pipeline is Scenario -> System -> kernel -> Result::

    import tilldyn
    scenario = tilldyn.load("paper-goriachkin")
    result = tilldyn.simulate(scenario, variant="classic")
    result.summary()["metrics"]["reverse_travel"]
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("tilldyn")
except PackageNotFoundError:  # pragma: no cover - running from a source tree
    __version__ = "0.0.0"

from tilldyn.errors import InputError, RunError, TilldynError  # noqa: E402
from tilldyn.result import Result  # noqa: E402
from tilldyn.scenario import Scenario, load, loads  # noqa: E402
from tilldyn.simulate import simulate  # noqa: E402

__all__ = ["InputError", "Result", "RunError", "Scenario", "TilldynError", "__version__",
           "load", "loads", "simulate"]
