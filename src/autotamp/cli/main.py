"""``autotamp``: the command-line entry point; each command lives in its own module."""

from __future__ import annotations

import typer

from autotamp.cli.check import check_command
from autotamp.cli.evaluate import dataset_app, eval_command, report_command
from autotamp.cli.plan import plan_command
from autotamp.cli.scenarios import maze_command, scenarios_command, show_command
from autotamp.cli.serve import serve_command
from autotamp.cli.solve import solve_command, verify_command

app = typer.Typer(
    name="autotamp",
    help="Natural-language robot tasks to verified, timed trajectories via Signal Temporal Logic.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


@app.callback()
def main() -> None:
    """autotamp: translate, check, plan and verify STL robot tasks."""


app.command("check")(check_command)
app.command("plan")(plan_command)
app.command("scenarios")(scenarios_command)
app.command("show")(show_command)
app.command("maze")(maze_command)
app.command("eval")(eval_command)
app.command("report")(report_command)
app.add_typer(dataset_app, name="dataset")
app.command("solve")(solve_command)
app.command("verify")(verify_command)
app.command("serve")(serve_command)


if __name__ == "__main__":  # pragma: no cover
    app()
