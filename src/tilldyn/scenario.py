"""Scenario files: TOML with units, validated and converted to SI once, at load.

A scenario names the aggregate, its resistance terms, the driver's traction law and how to
simulate it. ``docs/scenario-reference.md`` documents every field.
"""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, ValidationError, field_validator

from tilldyn import presets, units
from tilldyn.units import toml_repr
from tilldyn.control import LAWS, TractionLaw
from tilldyn.errors import InputError, hint, one_of
from tilldyn.fields import Quantity, Section
from tilldyn.models import MODELS, ResistanceModel, Term
from tilldyn.models.variants import known_variant


class Aggregate(Section):
    """The aggregate as a material point (paper eqs. 1, 8).

    Attributes
    ----------
    M : float
        Tractor mass [kg], > 0.
    m : float
        Implement (or trailer) mass [kg], >= 0.
    g : float
        Gravitational acceleration [m/s^2]; 9.81 by default, the paper's value.
    """

    M: Quantity(units.MASS, gt=0.0)
    m: Quantity(units.MASS, ge=0.0) = 0.0
    g: Quantity(units.ACCELERATION, gt=0.0) = 9.81


class Simulation(Section):
    """How to integrate the scenario.

    Attributes
    ----------
    variant : str
        How static resistance parts act: ``classic``, ``modified``, ``smooth`` or ``exact``.
    steps : int
        Number N of constant RK4 steps over ``[0, t_end]`` (the paper: 140000).
    t_end : float
        End time [s].
    thin : int
        Keep every `thin`-th step in the output trajectory; the step itself is unchanged.
    smooth_speed : float
        Speed scale ``v_s`` of the ``smooth`` variant [m/s].
    solver : str
        ``rk4`` (fixed step, the paper's) or ``events`` (adaptive, every switch located).
    rtol, atol : float
        The ``events`` solver's relative tolerance and absolute tolerance [m, m/s].
    max_step : float, optional
        The ``events`` solver's largest step [s], and the spacing at which it looks for the
        end of a sliding mode; ``t_end / 200`` by default.
    max_events : int
        How many switches the ``events`` solver allows before it stops with a message.
    """

    variant: str = "modified"
    solver: str = "rk4"
    steps: int = 140_000
    t_end: Quantity(units.TIME, gt=0.0) = 14.0
    thin: int = 1
    smooth_speed: Quantity(units.SPEED, gt=0.0) = 0.01
    rtol: Quantity(units.NUMBER, ge=1e-14, le=1e-2) = 1e-10
    atol: Quantity(units.NUMBER, ge=1e-16, le=1e-2) = 1e-12
    max_step: Quantity(units.TIME, gt=0.0, optional=True) = None
    max_events: int = 10_000

    _known_variant = field_validator("variant")(known_variant)

    @field_validator("solver")
    @classmethod
    def _known_solver(cls, value):
        from tilldyn.solvers import SOLVERS

        if value not in SOLVERS:
            raise ValueError(f"unknown solver {value!r}{hint(value, SOLVERS)}")
        return value

    @field_validator("steps", "thin", "max_events", mode="before")
    @classmethod
    def _positive_count(cls, value):
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise ValueError(f"expected a whole number of at least 1, got {toml_repr(value)}")
        return value


class Scenario(BaseModel):
    """A validated scenario, every value in SI units. Build one with :func:`tilldyn.load`.

    Attributes
    ----------
    title : str
        A one-line title.
    aggregate : Aggregate
    resistance : tuple of ResistanceModel
        The resistance terms, summed; none for a free-rolling aggregate.
    traction : TractionLaw
    simulation : Simulation
    source : str
        Where it was read from: a path, or ``preset:<name>``.
    """

    model_config = ConfigDict(frozen=True, arbitrary_types_allowed=True)

    title: str
    aggregate: Aggregate
    resistance: tuple[ResistanceModel, ...]
    traction: TractionLaw
    simulation: Simulation
    source: str = "<memory>"

    def terms(self) -> list[Term]:
        """The resistance terms for this aggregate, in file order."""
        a = self.aggregate
        return [model.term(a.M, a.m, a.g) for model in self.resistance]


_SECTIONS = {"title", "aggregate", "resistance", "traction", "simulation"}


def load(source: str | Path) -> Scenario:
    """Load a scenario from a TOML file or a built-in preset.

    Parameters
    ----------
    source : str or Path
        A path to a ``.toml`` file, or a preset name (``tilldyn presets`` lists them).

    Returns
    -------
    Scenario

    Raises
    ------
    InputError
        One line naming the file, the field and what would be right.
    """
    path = Path(source)
    if path.is_file():
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as error:
            raise InputError(f"{path}: cannot read it as text ({error})") from None
        return loads(text, where=str(path), base=path.parent)
    if path.is_dir():
        raise InputError(f"{path}: is a folder; expected a scenario .toml file or a preset name")
    name = str(source)
    if name in presets.names():
        return loads(presets.text(name), where=f"preset:{name}", base=Path("."))
    if path.suffix == ".toml" or path.parent != Path("."):
        raise InputError(f"{path}: no such file")
    raise InputError(f"no scenario file or preset named {name!r}"
                     f"{hint(name, presets.names(), 'presets are')}")


def loads(text: str, where: str = "<string>", base: Path = Path(".")) -> Scenario:
    """Load a scenario from TOML text; `where` names it in messages, `base` anchors relative paths."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise InputError(f"{where}: not a valid TOML file ({error})") from None
    for key in data:
        if key not in _SECTIONS:
            raise InputError(f"{where}: unknown field {key!r}"
                             f"{hint(key, _SECTIONS, 'a scenario has')}")
    for key in ("title", "aggregate", "traction"):
        if key not in data:
            raise InputError(f"{where}: missing {_table_name(key)}; see 'tilldyn show paper-vehicle'")
    if not isinstance(data["title"], str):
        raise InputError(f"{where}: title: expected text such as \"my tractor\"")
    for key in ("aggregate", "traction", "simulation"):
        if key in data and not isinstance(data[key], dict):
            raise InputError(f"{where}: {key}: expected a table [{key}]")
    resistance = data.get("resistance", [])
    if not isinstance(resistance, list) or not all(isinstance(r, dict) for r in resistance):
        raise InputError(f"{where}: resistance: expected tables [[resistance]], one per term")
    context = {"base": str(base)}
    models = tuple(
        _validate(_pick(MODELS, entry, "model", f"{where}: [[resistance]] #{i}"), entry,
                  f"{where}: [[resistance]] #{i} ({entry['model']})", context)
        for i, entry in enumerate(resistance, start=1)
    )
    labels = [model.name or model.key for model in models]
    for label in labels:
        if labels.count(label) > 1:
            raise InputError(f"{where}: [[resistance]]: two terms are called {label!r}; "
                             "give each a distinct name = \"...\"")
    law_cls = _pick(LAWS, data["traction"], "law", f"{where}: [traction]")
    return Scenario(
        title=data["title"],
        aggregate=_validate(Aggregate, data["aggregate"], f"{where}: [aggregate]", context),
        resistance=models,
        traction=_validate(law_cls, data["traction"], f"{where}: [traction]", context),
        simulation=_validate(Simulation, data.get("simulation", {}), f"{where}: [simulation]",
                             context),
        source=where,
    )


def _table_name(key: str) -> str:
    return {"title": "title = \"...\"", "resistance": "[[resistance]]"}.get(key, f"[{key}]")


def _pick(registry: dict[str, type], entry: dict, field: str, where: str) -> type:
    """The class that `entry`'s `field` names in `registry`."""
    name = entry.get(field)
    if name is None:
        raise InputError(f"{where} {field}: missing value; choose {one_of(registry)}")
    if not isinstance(name, str):
        raise InputError(f"{where} {field}: expected text in quotes, got {toml_repr(name)}")
    if name not in registry:
        raise InputError(f"{where} {field}: unknown {field} {toml_repr(name)}"
                         f"{hint(name, registry)}")
    return registry[name]


def _validate(cls: type[Section], data: dict[str, Any], where: str, context: dict) -> Section:
    """Validate one table, turning the first error into one line that says what would be right."""
    try:
        return cls.model_validate(data, context=context)
    except ValidationError as error:
        # A misspelt field is also a missing one: name the misspelling, it is the cause.
        first = min(error.errors(), key=lambda e: e["type"] != "extra_forbidden")
        raise InputError(f"{where} {_describe(cls, first)}") from None


def _describe(cls: type[Section], error: dict) -> str:
    """One line for one pydantic error of a table of class `cls`."""
    loc = [str(part) for part in error["loc"]]
    field = loc[0] if loc else ""
    kind = error["type"]
    fields = [name for name in cls.model_fields if name not in ("key", "code")]
    if kind == "extra_forbidden":
        return f"{field}: unknown field{hint(field, fields, 'fields here are')}"
    if kind == "missing":
        dim = cls.dims().get(field)
        expected = f"; expected {dim.article} {dim.label} such as '{dim.example}'" if dim else ""
        return f"{field}: missing value{expected}"
    if kind == "string_type":
        return f"{field}: expected text in quotes, got {toml_repr(error['input'])}"
    message = error["msg"].removeprefix("Value error, ")
    if field and not loc[1:]:
        return f"{field}: {message}"
    if field:
        return f"{'.'.join(loc)}: {message}"
    return message
