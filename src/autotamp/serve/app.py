"""The web app: ``create_app(settings)`` builds the FastAPI application behind ``autotamp serve``.

All state (the job manager, the scenario catalogue, the settings) lives on ``app.state``; nothing
is kept at module level, so tests build as many apps as they like.
"""

from __future__ import annotations

import asyncio
import json
import re
import threading
import time
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from importlib import resources
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any

from fastapi import FastAPI, Header, HTTPException, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response, StreamingResponse
from fastapi.staticfiles import StaticFiles
from starlette.middleware.trustedhost import TrustedHostMiddleware

from autotamp.llm import load_config
from autotamp.serve.catalogue import Catalogue, UploadError
from autotamp.serve.jobs import JobManager, QueueFull, UnknownJob
from autotamp.serve.limits import BodyLimit, SafeHeaders, first_problem
from autotamp.serve.schemas import Health, JobIn, JobOut, ScenarioDetail, ScenarioSummary, ServerConfig, UploadIn
from autotamp.serve.settings import ServeSettings
from autotamp.serve.worker import JobTask, Runner, run_task

__all__ = ["create_app", "STATIC", "PAGE_POLICY"]

STATIC = Path(str(resources.files("autotamp.serve") / "static"))
PAGE_POLICY = (
    "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; connect-src 'self'; "
    "base-uri 'none'; form-action 'self'; frame-ancestors 'none'"
)
"""The page's Content-Security-Policy: only its own script and styles, no inline code at all."""
_LOCAL_HOSTS = ["127.0.0.1", "localhost", "[::1]", "::1"]
_SSE_POLL_S = 0.03
_SSE_KEEPALIVE_S = 15.0
_EVENT_INDEX = re.compile(r"[0-9]{1,18}")
"""A ``Last-Event-ID`` the server reads: ASCII digits (``"²".isdigit()`` holds, but ``int("²")`` fails)."""


def _version() -> str:
    try:
        return version("autotamp")
    except PackageNotFoundError:  # pragma: no cover - running from a source tree
        return "unknown"


def _event_index(last_event_id: str | None) -> int:
    """The event a client last saw, from its ``Last-Event-ID`` (-1, from the start, unless it is a plain index)."""
    if last_event_id is None or not _EVENT_INDEX.fullmatch(last_event_id):
        return -1
    return int(last_event_id)


def _json_file(document: dict[str, Any], filename: str) -> Response:
    """A download, byte for byte what the CLI writes."""
    return Response(json.dumps(document, indent=2) + "\n", media_type="application/json",
                    headers={"Content-Disposition": f'attachment; filename="{filename}"'})


def create_app(settings: ServeSettings = ServeSettings(), *, runner: Runner = run_task) -> FastAPI:
    """The application; ``runner`` is what a worker process does with a job (tests give a slow one)."""
    secrets = [p.api_key for p in load_config().providers.values() if p.api_key is not None]
    manager = JobManager(workers=settings.jobs, queue=settings.queue, job_timeout=settings.job_timeout,
                         keep=settings.keep_jobs, secrets_=secrets, runner=runner)
    catalogue = Catalogue(settings.keep_uploads)

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        manager.start()
        if settings.warm_up:
            threading.Thread(target=catalogue.warm, name="autotamp-catalogue", daemon=True).start()
        try:
            yield
        finally:
            await asyncio.to_thread(manager.close)

    app = FastAPI(
        title="autotamp",
        version=_version(),
        summary="Natural-language robot tasks to verified STL plans: the API behind `autotamp serve`.",
        lifespan=lifespan,
    )
    app.state.settings, app.state.jobs, app.state.catalogue = settings, manager, catalogue
    if settings.local_only:
        app.add_middleware(TrustedHostMiddleware, allowed_hosts=[*_LOCAL_HOSTS, settings.host])
    app.add_middleware(BodyLimit, limit=settings.max_body)
    app.add_middleware(SafeHeaders)
    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    @app.exception_handler(RequestValidationError)
    async def _invalid(request: Request, error: RequestValidationError) -> JSONResponse:
        return JSONResponse({"detail": first_problem(list(error.errors()))}, status_code=422)

    @app.exception_handler(Exception)
    async def _internal(request: Request, error: Exception) -> JSONResponse:  # pragma: no cover - a bug
        return JSONResponse({"detail": f"internal error ({type(error).__name__}); the server goes on"}, status_code=500)

    def job_or_404(job_id: str) -> Any:
        try:
            return manager.get(job_id)
        except UnknownJob as error:
            raise HTTPException(404, str(error.args[0])) from None

    @app.get("/", include_in_schema=False)
    async def page() -> FileResponse:
        return FileResponse(STATIC / "index.html", headers={"Content-Security-Policy": PAGE_POLICY,
                                                            "Cache-Control": "no-cache"})

    @app.get("/api/health", response_model=Health, tags=["server"])
    async def health() -> dict[str, Any]:
        """Whether the server answers, whether it is warmed up (scenarios read, job processes ready), how busy it is."""
        return {"status": "ok", "ready": manager.warm and (catalogue.warmed or not settings.warm_up),
                "jobs": manager.counts()}

    @app.get("/api/config", response_model=ServerConfig, tags=["server"])
    async def config() -> dict[str, Any]:
        """The translators on offer, the model's name (never its key) and the limits."""
        return {
            "model": settings.model,
            "translators": ["offline", "llm"] if settings.model else ["offline"],
            "limits": {"instruction_chars": settings.max_instruction, "upload_bytes": settings.max_upload,
                       "body_bytes": settings.max_body, "planner_s": settings.time_limit,
                       "job_timeout_s": settings.job_timeout, "jobs": settings.jobs, "queue": settings.queue},
            "version": _version(),
        }

    @app.get("/api/scenarios", response_model=list[ScenarioSummary], tags=["scenarios"])
    def scenarios() -> list[dict[str, Any]]:
        """The built-in scenarios."""
        return [entry.summary() for entry in app.state.catalogue.builtins()]

    @app.get("/api/scenarios/{key}", response_model=ScenarioDetail, tags=["scenarios"])
    def scenario(key: str) -> dict[str, Any]:
        """A scenario with what the page draws (regions, robots) and its example tasks."""
        try:
            return app.state.catalogue.detail(key)
        except KeyError as error:
            raise HTTPException(404, str(error.args[0])) from None

    @app.post("/api/scenarios", response_model=ScenarioDetail, status_code=201, tags=["scenarios"])
    def upload(body: UploadIn) -> dict[str, Any]:
        """Upload a scenario file (YAML or JSON text), validated as the CLI validates one; 400 says what is wrong."""
        size = len(body.text.encode("utf-8"))
        if size > settings.max_upload:
            raise HTTPException(413, f"{body.filename}: {size} bytes, over the {settings.max_upload}-byte upload limit")
        try:
            entry = app.state.catalogue.upload(body.filename, body.text)
        except UploadError as error:
            raise HTTPException(400, str(error)) from None
        return app.state.catalogue.detail(entry.id)

    @app.post("/api/jobs", response_model=JobOut, status_code=202, tags=["jobs"],
              responses={429: {"description": "Busy: every worker and queue place is taken; see Retry-After."}})
    def submit(body: JobIn) -> dict[str, Any]:
        """Plan an instruction: translate, check, plan and verify, as ``autotamp plan`` does."""
        instruction = body.instruction.strip()
        if not instruction:
            raise HTTPException(422, "instruction: give the task in plain words")
        if len(instruction) > settings.max_instruction:
            raise HTTPException(413, f"instruction: {len(instruction)} characters, over the limit of "
                                f"{settings.max_instruction}")
        if body.translator == "llm" and not settings.model:
            raise HTTPException(400, "translator llm: this server has no model (start it with --model KIND:NAME); "
                                "choose the offline translator")
        try:
            entry = app.state.catalogue.get(body.scenario)
        except KeyError as error:
            raise HTTPException(400, f"scenario: {error.args[0]}") from None
        task = JobTask(instruction, entry.scenario, entry.source, body.translator,
                       settings.model if body.translator == "llm" else None, settings.time_limit, settings.cache)
        try:
            return manager.submit(task, entry.id).to_dict()
        except QueueFull as error:
            raise HTTPException(429, str(error), headers={"Retry-After": str(error.retry_after)}) from None

    @app.get("/api/jobs/{job_id}", response_model=JobOut, tags=["jobs"])
    async def job(job_id: str) -> dict[str, Any]:
        """A job's status, its steps so far and, once done, its result."""
        return job_or_404(job_id).to_dict()

    @app.post("/api/jobs/{job_id}/cancel", response_model=JobOut, tags=["jobs"])
    def cancel(job_id: str) -> dict[str, Any]:
        """Cancel a job (a finished job stays as it was)."""
        try:
            return manager.cancel(job_id).to_dict()
        except UnknownJob as error:
            raise HTTPException(404, str(error.args[0])) from None

    @app.get("/api/jobs/{job_id}/events", tags=["jobs"], response_class=StreamingResponse,
             responses={200: {"content": {"text/event-stream": {}},
                              "description": "Server-sent events: status, step (one per loop step), end (the job)."}})
    async def events(job_id: str, last_event_id: str | None = Header(None)) -> StreamingResponse:
        """The job's progress as server-sent events, from the start or after ``Last-Event-ID``."""
        job_or_404(job_id)
        after = _event_index(last_event_id)

        async def stream() -> AsyncIterator[str]:
            sent, quiet = after, time.monotonic()
            while True:
                try:
                    new, ended = manager.events(job_id, sent)
                except UnknownJob:
                    return
                for event in new:
                    yield f"id: {event.index}\nevent: {event.kind}\ndata: {json.dumps(event.data)}\n\n"
                    sent, quiet = event.index, time.monotonic()
                if ended:
                    return
                if time.monotonic() - quiet > _SSE_KEEPALIVE_S:
                    yield ": still working\n\n"
                    quiet = time.monotonic()
                await asyncio.sleep(_SSE_POLL_S)

        return StreamingResponse(stream(), media_type="text/event-stream",
                                 headers={"Cache-Control": "no-cache", "X-Accel-Buffering": "no"})

    @app.get("/api/jobs/{job_id}/plan.json", tags=["jobs"])
    async def plan_json(job_id: str) -> Response:
        """The job's ``plan.json``, as ``autotamp plan`` writes it."""
        view = job_or_404(job_id)
        if view.status not in ("done", "failed", "cancelled"):
            raise HTTPException(409, f"job {job_id} is {view.status}; plan.json comes when it is done")
        if view.result is None or view.result.get("plan") is None:
            reason = view.error or (view.result or {}).get("message", "")
            raise HTTPException(404, f"job {job_id} made no plan ({reason})")
        return _json_file(view.result["plan"], "plan.json")

    @app.get("/api/jobs/{job_id}/transcript.json", tags=["jobs"])
    async def transcript_json(job_id: str) -> Response:
        """The job's ``transcript.json``, which ``autotamp plan --replay`` repeats."""
        view = job_or_404(job_id)
        if view.status not in ("done", "failed", "cancelled"):
            raise HTTPException(409, f"job {job_id} is {view.status}; transcript.json comes when it is done")
        document = manager.transcript(job_id)
        if document is None:
            raise HTTPException(404, f"job {job_id} has no transcript ({view.error})")
        return _json_file(document, "transcript.json")

    return app
