"""``autotamp serve``: the local web page and its JSON API (needs the ``web`` extra)."""

from __future__ import annotations

import importlib.util
import os

import typer

from autotamp.llm import LLMError, make_backend
from autotamp.llm.config import MODEL_ENV

__all__ = ["serve_command", "WEB_EXTRA_HINT"]

WEB_EXTRA_HINT = "pip install 'autotamp[web]'"


def _fail(message: str) -> typer.Exit:
    typer.echo(f"error: {message}", err=True)
    return typer.Exit(code=2)


def serve_command(
    host: str = typer.Option("127.0.0.1", "--host", help="Address to listen on; other than loopback, anyone who reaches it can run jobs."),
    port: int = typer.Option(8000, "--port", help="Port to listen on."),
    model: str = typer.Option("", "--model", "-m", help=f"The model the page may use besides the offline translator (or ${MODEL_ENV})."),
    jobs: int = typer.Option(2, "--jobs", help="Jobs that run at once, each in its own process."),
    queue: int = typer.Option(8, "--queue", help="Jobs that may wait; beyond them a submission is refused with 429."),
    time_limit: float = typer.Option(30.0, "--time-limit", help="Planner seconds per job."),
) -> None:
    """Serve a page to type a task over a map, watch the loop and the robots; JSON API under /api/."""
    missing = [name for name in ("fastapi", "uvicorn") if importlib.util.find_spec(name) is None]
    if missing:
        raise _fail(f"autotamp serve needs the web extra ({', '.join(missing)} not installed): {WEB_EXTRA_HINT}")
    model = model or os.environ.get(MODEL_ENV, "")
    try:
        if model:
            make_backend(model, cache=False)  # a wrong spec or a missing key is said now, not per job
        from autotamp.serve import ServeSettings, create_app

        settings = ServeSettings(host=host, port=port, model=model or None, jobs=jobs, queue=queue, time_limit=time_limit)
        app = create_app(settings)
    except (ValueError, LLMError) as error:
        raise _fail(str(error)) from None
    import uvicorn

    if not settings.local_only:
        typer.echo(f"warning: listening on {host}, not on loopback: anyone who can reach it can run jobs"
                   f"{' and spend the model' if model else ''}; the default is 127.0.0.1", err=True)
    shown = f"[{host}]" if ":" in host else host
    typer.echo(f"autotamp serve: http://{shown}:{port}/ (API at /api/, its description at /docs); "
               f"translators: offline{', ' + model if model else ''}; {jobs} jobs at once; Ctrl-C stops")
    uvicorn.run(app, host=host, port=port, log_level="warning")
