"""``autotamp serve``: a local web page (and JSON API) to try a task and watch the robots do it.

Needs the ``web`` extra (``pip install 'autotamp[web]'``: FastAPI and uvicorn).  The library never
imports this package; it imports the library.  Build the app with :func:`create_app`; see
``docs/serve.md``.
"""

from autotamp.serve.app import create_app
from autotamp.serve.settings import ServeSettings

__all__ = ["create_app", "ServeSettings"]
