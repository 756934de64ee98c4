"""The `sandgen` command. Each area registers its commands from services.cli."""

import typer

from services.cli import assembly, families, fit, geometry, model, models, security, service

app = typer.Typer(
    help="Synthesise realistic sand grains and granular assemblies.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
bench_app = typer.Typer(help="Benchmarks (figures for the README).", no_args_is_help=True)
app.add_typer(bench_app, name="bench")

for module in (geometry, families, model, fit, service, assembly, security, models):
    module.register(app, bench_app)
