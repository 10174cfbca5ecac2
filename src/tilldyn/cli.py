"""The ``tilldyn`` command: the paper's figures, runs of any scenario, and the presets."""

from __future__ import annotations

import sys
from pathlib import Path

import click

from tilldyn import __version__, presets, units
from tilldyn.errors import InputError, TilldynError, hint

_NONE_MEANS = {"t_start": "never moves", "t_cutoff": "not cut off", "t_stop": "never stops"}


def _cell(key: str, metrics: dict) -> str:
    """A metric as the table shows it; what an absent one means, in words."""
    value = metrics.get(key)
    if value is not None:
        return f"{value:.6g}"
    if key in ("stop_time", "stop_distance"):  # no stop, or a stop without a cut-off
        return _NONE_MEANS["t_stop" if metrics["t_stop"] is None else "t_cutoff"]
    return _NONE_MEANS.get(key, "-")


class _Time(click.ParamType):
    """A time with a unit (``"20 s"``, ``"1 min"``); a bare number is seconds."""

    name = "TIME"

    def convert(self, value, param, ctx):
        try:
            float(value)
            text = f"{value} s"  # a bare number, "1e1" included, is seconds
        except ValueError:
            text = value
        try:
            seconds = units.to_si(text, units.TIME)
        except ValueError as error:
            self.fail(str(error), param, ctx)
        if not seconds > 0:
            self.fail(f"expected a time > 0 s, got {value!r}", param, ctx)
        return seconds


def _solver(ctx, param, value):
    """Check --solver against the registry, naming the closest valid one."""
    from tilldyn.solvers import SOLVERS

    if value is not None and value not in SOLVERS:
        raise click.BadParameter(f"unknown solver {value!r}{hint(value, SOLVERS)}")
    return value


def _variant(ctx, param, value):
    """Check --variant against the registry, naming the closest valid one."""
    from tilldyn.models import get_variant

    if value is not None:
        try:
            get_variant(value)
        except ValueError as error:
            raise click.BadParameter(str(error)) from None
    return value


def _metrics_table(title: str, columns: dict[str, dict]):
    """A rich table: one row per metric, one column per run."""
    from rich.table import Table

    from tilldyn.metrics import units_of

    first = next(iter(columns.values()))
    table = Table(title=title, title_justify="left")
    table.add_column("metric")
    table.add_column("unit")
    for label in columns:
        table.add_column(label, justify="right")
    unit_of = units_of([k.removeprefix("energy_") for k in first if k.startswith("energy_")])
    for key in first:
        table.add_row(key, unit_of.get(key, ""), *(_cell(key, columns[label]) for label in columns))
    return table


def _notes(notes) -> list[str]:
    return [f"[yellow]note:[/yellow] {note}" for note in notes]


def _print(*renderables) -> None:
    from rich.console import Console

    console = Console(width=max(100, Console().width))
    for item in renderables:
        console.print(item)


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="tilldyn")
def cli():
    """Simulate an agricultural aggregate from rest, through work, to rest again."""


_out = click.option("--out", "out", required=True, type=click.Path(path_type=Path),
                    help="Folder for the outputs (created if missing).")
_force = click.option("--force", is_flag=True,
                      help="Replace tilldyn's output files if they exist in --out.")
_steps = click.option("--steps", type=click.IntRange(min=1), default=None,
                      help="rk4: the number N of steps over [0, t_end]; events: with --thin, "
                           "the spacing of the record (default: the scenario's).")
_thin = click.option("--thin", type=click.IntRange(min=1), default=None,
                     help="Keep every K-th step in the CSV and figures (default: the scenario's).")


@cli.command()
@_out
@_force
@_steps
@_thin
@click.option("--solver", default=None, callback=_solver,
              help="rk4 (the paper's method, default) or events (the exact solution of the "
                   "paper's equations).")
def paper(out, force, steps, thin, solver):
    """Reproduce the paper's Figs. 1-3: each preset in its classic and modified variant.

    Writes fig1.png, fig2.png, fig3.png, one CSV per case and variant, and summary.json.
    """
    from tilldyn.io.output import Outputs, write_csv, write_figure, write_json
    from tilldyn.paper import FIGURES, csv_name, figures, output_names, run_paper

    outputs = Outputs(out, output_names(), force)
    results = run_paper(steps=steps, thin=thin, solver=solver)
    with outputs:
        for fig, figure in figures(results).items():
            write_figure(outputs.path(f"{fig}.png"), figure)
        for preset, runs in results.items():
            for variant, result in runs.items():
                write_csv(outputs.path(csv_name(preset, variant)), result.columns())
        write_json(outputs.path("summary.json"),
                   {preset: {v: r.summary() for v, r in runs.items()}
                    for preset, runs in results.items()})
    notes = [f"{preset} ({variant}): {note}" for preset, runs in results.items()
             for variant, result in runs.items() for note in result.notes]
    _print(*(_metrics_table(f"{fig}: {preset}",
                            {v: r.metrics for v, r in results[preset].items()})
             for fig, preset in FIGURES.items()),
           *_notes(notes), f"Wrote {len(output_names())} files to {out}")


@cli.command()
@click.argument("scenario")
@_out
@click.option("--variant", default=None, callback=_variant,
              help="classic, modified, smooth or exact (default: the scenario's).")
@click.option("--solver", default=None, callback=_solver,
              help="rk4 (fixed step, the paper's) or events (every switch located, exact; "
                   "default: the scenario's).")
@_steps
@click.option("--t-end", "t_end", type=_Time(), default=None,
              help="End time, e.g. '20 s' (a bare number is seconds; default: the scenario's).")
@_thin
@_force
def run(scenario, out, variant, solver, steps, t_end, thin, force):
    """Simulate SCENARIO (a TOML file or a preset name) and write its outputs to --out.

    Writes timeseries.csv (t,x,v,a,traction,resistance, then one column per term, SI units),
    summary.json and plot.png.
    """
    from tilldyn.io.output import Outputs, write_figure, write_json
    from tilldyn.scenario import load
    from tilldyn.simulate import simulate

    loaded = load(scenario)
    outputs = Outputs(out, ["timeseries.csv", "summary.json", "plot.png"], force)
    result = simulate(loaded, variant=variant, solver=solver, steps=steps, t_end=t_end,
                      thin=thin)
    with outputs:
        result.to_csv(outputs.path("timeseries.csv"))
        write_json(outputs.path("summary.json"), result.summary())
        write_figure(outputs.path("plot.png"), result.plot())
    label = f"{result.variant}, {result.solver}"
    _print(_metrics_table(f"{loaded.title}", {label: result.metrics}),
           *_notes(result.notes), f"Wrote timeseries.csv, summary.json and plot.png to {out}")


@cli.command()
@click.argument("scenario")
@_out
@click.option("--solver", default="events", show_default=True, callback=_solver,
              help="rk4 or events; events gives the mode timeline.")
@_steps
@click.option("--t-end", "t_end", type=_Time(), default=None,
              help="End time, e.g. '20 s' (a bare number is seconds; default: the scenario's).")
@_thin
@_force
def compare(scenario, out, solver, steps, t_end, thin, force):
    """Run SCENARIO in every variant and compare them: the paper's central comparison.

    Writes compare.png (space, speed, traction and resistance against time, and the mode
    timeline), metrics.csv (one column per variant) and summary.json.
    """
    from tilldyn.io.output import Outputs, write_csv_rows, write_figure, write_json
    from tilldyn.models import VARIANTS
    from tilldyn.plot import plot_variants
    from tilldyn.scenario import load
    from tilldyn.simulate import simulate

    loaded = load(scenario)
    outputs = Outputs(out, ["compare.png", "metrics.csv", "summary.json"], force)
    results = {name: simulate(loaded, variant=name, solver=solver, steps=steps, t_end=t_end,
                              thin=thin) for name in VARIANTS}
    first = next(iter(results.values()))
    with outputs:
        write_figure(outputs.path("compare.png"),
                     plot_variants(results, f"{loaded.title} ({solver})"))
        write_csv_rows(outputs.path("metrics.csv"), ["metric", "unit", *results],
                       [[key, first.summary()["units"].get(key, ""),
                         *(r.metrics[key] for r in results.values())]
                        for key in first.metrics])
        write_json(outputs.path("summary.json"), {v: r.summary() for v, r in results.items()})
    notes = [f"{variant}: {note}" for variant, r in results.items() for note in r.notes]
    _print(_metrics_table(f"{loaded.title} ({solver})", {v: r.metrics for v, r in results.items()}),
           *_notes(notes), f"Wrote compare.png, metrics.csv and summary.json to {out}")


@cli.command(name="presets")
def list_presets():
    """List the built-in scenarios."""
    from tilldyn.scenario import load

    for name in presets.names():
        click.echo(f"{name:20s} {load(name).title}")


@cli.command()
@click.argument("name")
def show(name):
    """Print preset NAME's TOML, ready to copy and edit."""
    if name not in presets.names():
        raise InputError(f"no preset named {name!r}{hint(name, presets.names(), 'presets are')}")
    click.echo(presets.text(name), nl=False)


def main(argv=None) -> int:
    """Run the command line; every error is one line on stderr and a non-zero status."""
    if not (sys.argv[1:] if argv is None else argv):
        with click.Context(cli, info_name="tilldyn") as ctx:
            click.echo(cli.get_help(ctx))
        return 0
    try:
        cli.main(args=argv, prog_name="tilldyn", standalone_mode=False)
    except click.UsageError as error:
        where = error.ctx.command_path if error.ctx else "tilldyn"
        message = " ".join(error.format_message().split())
        click.echo(f"{where}: error: {message} (see '{where} --help')", err=True)
        return 2
    except TilldynError as error:
        click.echo(f"tilldyn: error: {error}", err=True)
        return error.exit_code
    except click.exceptions.Exit as done:
        return done.exit_code
    except OSError as error:  # the disk filled, a folder vanished: the outputs were not kept
        click.echo(f"tilldyn: error: {error.filename or ''}: {error.strerror}", err=True)
        return 1
    except click.Abort:
        click.echo("tilldyn: interrupted", err=True)
        return 130
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
