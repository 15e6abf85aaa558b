"""The leaderboard web app (FastAPI): pages, upload form and JSON API over :class:`~leaderboard.storage.Store`.

Routes:

* ``GET /``: the leaderboard (per protocol, best first; click a column header to sort).
* ``GET /submissions/{id}``: status, scores, per-scene results and the SR-vs-SS_global plot (inline SVG).
* ``GET /submit``, ``POST /submit``: the upload form (file + token field; browsers cannot send a bearer header).
* ``POST /api/submissions``: multipart field ``file`` (the ``.tar.gz``), optional form field ``protocol``,
  header ``Authorization: Bearer TOKEN``; 201 ``{"id", "status", "url"}``; 401 without or with a wrong token;
  400 (or 413 when too large) with ``{"detail": reason}`` for a refused submission.
* ``GET /api/leaderboard[?protocol=ID]``: ranked entries as JSON.
* ``GET /api/submissions/{id}``: one submission with its evaluation, per-scene and per-episode results.

Every page carries a strict Content-Security-Policy (scripts only from ``/static``); user text is HTML-escaped.
"""

from __future__ import annotations

import contextlib
import html
import math
import tempfile
from collections.abc import AsyncIterator
from pathlib import Path
from typing import Annotated, Any

from fastapi import FastAPI, File, Form, Header, HTTPException, UploadFile
from fastapi.responses import HTMLResponse, JSONResponse, RedirectResponse, Response

from leaderboard.errors import LeaderboardError, StorageError, SubmissionError
from leaderboard.protocol import PROTOCOLS, get_protocol
from leaderboard.sandbox import isolation
from leaderboard.storage import Store, to_json
from leaderboard.submission import MAX_ARCHIVE_BYTES, validate_archive
from leaderboard.worker import WorkerPool
from metrics.leaderboard_scores import PRIMARY_SCORE, TIE_BREAK

__all__ = ["create_app"]

_CSP = ("default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; form-action 'self';"
        " frame-ancestors 'none'; base-uri 'none'")  # fmt: skip
_CSS = """body{font-family:sans-serif;margin:2em;max-width:72em}table{border-collapse:collapse}
td,th{border:1px solid #ccc;padding:.3em .6em;text-align:right}th{cursor:pointer;background:#eee}
td.l,th.l{text-align:left}.failed{color:#b00}.done{color:#070}"""
_JS = """document.querySelectorAll('table.sortable th').forEach((th, i) => th.addEventListener('click', () => {
  const body = th.closest('table').tBodies[0], rows = Array.from(body.rows);
  const asc = th.dataset.dir !== 'asc'; th.dataset.dir = asc ? 'asc' : 'desc';
  const val = r => { const t = r.cells[i].textContent.trim(), n = parseFloat(t); return isNaN(n) ? t : n; };
  rows.sort((a, b) => { const x = val(a), y = val(b); return (x > y ? 1 : x < y ? -1 : 0) * (asc ? 1 : -1); });
  rows.forEach(r => body.appendChild(r));
}));"""


def _e(value: Any) -> str:
    return html.escape(str(value), quote=True)


def _f(value: Any, digits: int = 3) -> str:
    return "-" if value is None or (isinstance(value, float) and math.isnan(value)) else f"{float(value):.{digits}f}"


def _page(title: str, body: str, refresh: bool = False) -> HTMLResponse:
    meta = '<meta http-equiv="refresh" content="2">' if refresh else ""
    doc = (f'<!doctype html><html lang="en"><head><meta charset="utf-8">{meta}<title>{_e(title)}</title>'
           '<link rel="stylesheet" href="/static/style.css"></head><body>'
           '<nav><a href="/">Leaderboard</a> | <a href="/submit">Submit</a></nav>'
           f'<h1>{_e(title)}</h1>{body}<script src="/static/sort.js"></script></body></html>')  # fmt: skip
    return HTMLResponse(doc, headers={"Content-Security-Policy": _CSP, "X-Content-Type-Options": "nosniff"})


def _plot(scenes: list[dict[str, Any]]) -> str:
    """Inline SVG scatter of SR (y) vs SS_global (x) per scene, axes [0, 1]."""
    w, h, m = 360, 260, 40
    pts = []
    for s in scenes:
        if s["ss_global"] is None or math.isnan(s["ss_global"]) or math.isnan(s["sr"]):
            continue
        x = m + s["ss_global"] * (w - 2 * m)
        y = h - m - s["sr"] * (h - 2 * m)
        pts.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="4" fill="#36c"><title>{_e(s["scene"])}: SS_global '
                   f'{s["ss_global"]:.3f}, SR {s["sr"]:.2f}</title></circle>')  # fmt: skip
    axes = (f'<line x1="{m}" y1="{h - m}" x2="{w - m}" y2="{h - m}" stroke="#000"/>'
            f'<line x1="{m}" y1="{m}" x2="{m}" y2="{h - m}" stroke="#000"/>'
            f'<text x="{w / 2}" y="{h - 8}" text-anchor="middle">SS_global vs reference scene</text>'
            f'<text x="12" y="{h / 2}" transform="rotate(-90 12 {h / 2})" text-anchor="middle">SR</text>'
            f'<text x="{m}" y="{h - m + 14}" text-anchor="middle">0</text>'
            f'<text x="{w - m}" y="{h - m + 14}" text-anchor="middle">1</text>'
            f'<text x="{m - 6}" y="{m + 4}" text-anchor="end">1</text>')  # fmt: skip
    head = f'<svg id="sr-vs-ss" width="{w}" height="{h}" role="img" aria-label="SR vs SS_global">'
    return f"{head}{axes}{''.join(pts)}</svg>"


MAX_BODY_BYTES = MAX_ARCHIVE_BYTES + 2**20
"""Largest upload request body: the archive plus the form's other fields and multipart framing."""
_UPLOADS = ("/api/submissions", "/submit")


class _UploadGuard:
    """ASGI middleware that answers an upload before its body is read: 411 without a Content-Length, 413 above
    :data:`MAX_BODY_BYTES`, and for the API (which takes a bearer header) 401 without a valid token, so a stranger
    cannot make the server receive and spool hundreds of megabytes. (The HTML form carries its token in the body;
    it is checked after reading, within the size cap.)"""

    def __init__(self, app: Any, store: Store) -> None:
        self.app, self.store = app, store

    async def __call__(self, scope: dict[str, Any], receive: Any, send: Any) -> None:
        if scope["type"] == "http" and scope["method"] == "POST" and scope["path"] in _UPLOADS:
            headers = {k.lower(): v for k, v in scope["headers"]}
            length = headers.get(b"content-length", b"")
            refusal = None
            if scope["path"] == "/api/submissions":
                auth = headers.get(b"authorization", b"").decode("latin-1")
                token = auth[7:].strip() if auth[:7].lower() == "bearer " else ""
                if not token or self.store.submitter_for_token(token) is None:
                    refusal = (401, "a valid bearer token is required (`scenebench leaderboard token add NAME`)")
            if refusal is None and not length.isdigit():
                refusal = (411, "an upload needs a Content-Length header")
            elif refusal is None and int(length) > MAX_BODY_BYTES:
                refusal = (413, f"the upload is {int(length)} bytes; the limit is {MAX_BODY_BYTES} bytes")
            if refusal is not None:
                response = JSONResponse({"detail": refusal[1]}, status_code=refusal[0],
                                        headers={"Connection": "close"})  # fmt: skip
                await response(scope, receive, send)
                return
        await self.app(scope, receive, send)


def _isolation(name: str) -> str:
    """The sandbox cell: a trusted-code run is marked, since nothing stopped it from writing its own score."""
    if name == "trusted-code":
        return ('<span class="trusted" title="evaluated without a sandbox (--trusted-code)">'
                "trusted code, unsandboxed</span>")
    return _e(name)


def create_app(db: str | Path, secret: bytes | None = None, default_protocol: str = "leaderboard-v1",
               worker: bool = True, poll_s: float = 1.0, trusted_code: bool = False,
               evaluators: int = 1) -> FastAPI:  # fmt: skip
    """The web app over the database ``db``; with ``worker``, a background :class:`Worker` evaluates the queue.

    Args:
        db: SQLite file.
        secret: Operator secret for test-split protocols.
        default_protocol: Protocol of uploads that name none.
        worker: Start the evaluation worker with the app.
        poll_s: Worker's queue poll interval, s.
        trusted_code: Evaluate uploads even where no sandbox isolates them (the page marks their scores).
        evaluators: Submissions evaluated side by side, each in its own evaluator process (:class:`WorkerPool`).

    Raises:
        SandboxUnavailable: ``worker`` on a machine where no sandbox isolates, without ``trusted_code``.
    """
    default_protocol = get_protocol(default_protocol).name
    if not isinstance(evaluators, int) or evaluators < 1:
        raise LeaderboardError(f"--evaluators {evaluators!r} must be an integer >= 1")
    if worker:
        isolation(trusted_code)  # refuse to serve strangers' code unisolated before accepting any upload
    store = Store(db)

    @contextlib.asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        if worker:
            app.state.worker = WorkerPool(store, evaluators, secret=secret, poll_s=poll_s, trusted_code=trusted_code)
            app.state.worker.start()
        yield
        if app.state.worker is not None:
            app.state.worker.stop()

    app = FastAPI(title="scenebench leaderboard", lifespan=lifespan)
    app.add_middleware(_UploadGuard, store=store)
    app.state.store = store
    app.state.worker = None

    def _accept(data: bytes, protocol: str | None, submitter: int) -> int:
        try:
            name = get_protocol(protocol or default_protocol).name  # stored as the registered id
        except LeaderboardError as err:
            raise HTTPException(400, str(err)) from None
        if len(data) > MAX_ARCHIVE_BYTES:
            raise HTTPException(413, f"archive is larger than {MAX_ARCHIVE_BYTES} bytes")
        with tempfile.TemporaryDirectory(prefix="scenebench-upload-") as scratch:
            try:
                manifest = validate_archive(data, Path(scratch))
            except SubmissionError as err:
                raise HTTPException(400, str(err)) from None
        sid = store.add_submission(manifest, data, name, submitter)
        if app.state.worker is not None:
            app.state.worker.wake()
        return sid

    def _submitter(token: str | None) -> int:
        sid = store.submitter_for_token(token) if token else None
        if sid is None:
            raise HTTPException(401, "a valid bearer token is required (`scenebench leaderboard token add NAME`)",
                                headers={"WWW-Authenticate": "Bearer"})  # fmt: skip
        return sid

    def _read(file: UploadFile) -> bytes:
        data = file.file.read(MAX_ARCHIVE_BYTES + 1)
        if len(data) > MAX_ARCHIVE_BYTES:
            raise HTTPException(413, f"archive is larger than {MAX_ARCHIVE_BYTES} bytes")
        return data

    @app.get("/static/style.css")
    def _css() -> Response:
        return Response(_CSS, media_type="text/css")

    @app.get("/static/sort.js")
    def _js() -> Response:
        return Response(_JS, media_type="text/javascript")

    @app.post("/api/submissions", status_code=201)
    def api_submit(
        file: Annotated[UploadFile, File()],
        protocol: Annotated[str | None, Form()] = None,
        authorization: Annotated[str | None, Header()] = None,
    ) -> JSONResponse:
        token = authorization[7:].strip() if authorization and authorization[:7].lower() == "bearer " else None
        submitter = _submitter(token)
        sid = _accept(_read(file), protocol, submitter)
        return JSONResponse({"id": sid, "status": "queued", "url": f"/submissions/{sid}"}, status_code=201)

    @app.get("/api/leaderboard")
    def api_leaderboard(protocol: str | None = None) -> Response:
        return Response(to_json(store.leaderboard(protocol)), media_type="application/json")

    @app.get("/api/submissions/{sid}")
    def api_submission(sid: int) -> Response:  # out-of-range ids are a StorageError, hence 404
        try:
            return Response(to_json(store.submission(sid)), media_type="application/json")
        except StorageError as err:
            raise HTTPException(404, str(err)) from None

    @app.get("/", response_class=HTMLResponse)
    def index(protocol: str | None = None) -> HTMLResponse:
        rows = store.leaderboard(protocol)
        cols = ("rank", "name", "authors", "protocol", "SR", "SPL", "BARN", "collision", "mean time s",
                "transferability", "episodes", "sandbox")  # fmt: skip
        head = "".join(f'<th class="{"l" if c in ("name", "authors", "protocol") else ""}">{_e(c)}</th>' for c in cols)
        body = "".join(
            f'<tr><td>{r["rank"]}</td><td class="l"><a href="/submissions/{r["id"]}">{_e(r["name"])}</a></td>'
            f'<td class="l">{_e(", ".join(r["authors"]))}</td><td class="l">{_e(r["protocol"])}</td>'
            f"<td>{_f(r['sr'])}</td><td>{_f(r['spl'])}</td><td>{_f(r['barn'])}</td><td>{_f(r['collision_rate'])}</td>"
            f"<td>{_f(r['mean_time_s'], 1)}</td><td>{_f(r['transferability'])}</td><td>{r['episodes']}</td>"
            f"<td>{_isolation(r['isolation'])}</td></tr>"
            for r in rows
        )
        recent = "".join(
            f'<li><a href="/submissions/{s["id"]}">#{s["id"]} {_e(s["name"])}</a> '
            f'<span class="{_e(s["status"])}">{_e(s["status"])}</span></li>'
            for s in store.submissions()[:20]
        )
        rule = f"Ranked by {PRIMARY_SCORE.upper()}; ties broken by {', '.join(TIE_BREAK)}."
        return _page("scenebench leaderboard", f'<p>{_e(rule)}</p><table class="sortable" id="leaderboard">'
                     f"<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table><h2>Recent submissions</h2>"
                     f"<ul>{recent}</ul>")  # fmt: skip

    @app.get("/submissions/{sid}", response_class=HTMLResponse)
    def submission_page(sid: int) -> HTMLResponse:
        try:
            s = store.submission(sid)
        except StorageError as err:
            raise HTTPException(404, str(err)) from None
        status = f'<p>Status: <b id="status" class="{_e(s["status"])}">{_e(s["status"])}</b></p>'
        if s["reason"]:
            status += f'<p id="reason" class="failed">{_e(s["reason"])}</p>'
        info = (f'<p>{_e(", ".join(s["authors"]))} &middot; policy <code>{_e(s["policy"])}</code> &middot; protocol '
                f'{_e(s["protocol"])}</p>')  # fmt: skip
        body = status + info
        ev = s["evaluation"]
        if ev:
            body += (f"<p>SR {_f(ev['sr'])} &middot; SPL {_f(ev['spl'])} &middot; BARN {_f(ev['barn'])} &middot; "
                     f"collision rate {_f(ev['collision_rate'])} &middot; mean time {_f(ev['mean_time_s'], 1)} s "
                     f"&middot; transferability {_f(ev['transferability'])} (reference {_e(ev['reference_scene'])})"
                     f" &middot; SR per tier {_e(ev['sr_per_tier'])}"
                     f" &middot; wall {_f(ev['wall_s'], 1)} s &middot; sandbox <span id='isolation'>"
                     f"{_isolation(ev['sandbox'].get('isolation', 'root'))}</span></p>")  # fmt: skip
            rows = "".join(
                f'<tr><td class="l">{_e(r["scene"])}</td><td class="l">{_e(r["tier"])}</td>'
                f"<td>{_f(r['ss_global'])}</td><td>{r['episodes']}</td><td>{_f(r['sr'])}</td><td>{_f(r['spl'])}</td>"
                f"<td>{_f(r['barn'])}</td><td>{_f(r['collision_rate'])}</td></tr>"
                for r in s["scenes"]
            )
            body += ('<table class="sortable" id="scenes"><thead><tr><th class="l">scene</th><th class="l">tier</th>'
                     "<th>SS_global</th><th>episodes</th><th>SR</th><th>SPL</th><th>BARN</th><th>collision</th></tr>"
                     f"</thead><tbody>{rows}</tbody></table>{_plot(s['scenes'])}")  # fmt: skip
        return _page(f"Submission #{sid}: {s['name']}", body, refresh=s["status"] in ("queued", "running"))

    def _form(message: str = "") -> HTMLResponse:
        options = "".join(
            f'<option value="{_e(p)}"{" selected" if p == default_protocol else ""}>{_e(p)}</option>'
            for p in PROTOCOLS.ids()
        )
        err = f'<p id="error" class="failed">{_e(message)}</p>' if message else ""
        return _page("Submit a policy", f'{err}<form method="post" action="/submit" enctype="multipart/form-data">'
                     '<p><label>Archive (.tar.gz with submission.toml) <input type="file" name="file" id="file" '
                     'required></label></p><p><label>Token <input type="password" name="token" id="token" required>'
                     f'</label></p><p><label>Protocol <select name="protocol" id="protocol">{options}</select></label>'
                     '</p><p><button type="submit" id="upload">Upload</button></p></form>')  # fmt: skip

    @app.get("/submit", response_class=HTMLResponse)
    def submit_form() -> HTMLResponse:
        return _form()

    @app.post("/submit")
    def submit_upload(
        file: Annotated[UploadFile, File()],
        token: Annotated[str, Form()] = "",
        protocol: Annotated[str | None, Form()] = None,
    ) -> Response:
        try:
            submitter = _submitter(token)
            sid = _accept(_read(file), protocol, submitter)
        except HTTPException as err:
            response = _form(str(err.detail))
            response.status_code = err.status_code
            return response
        return RedirectResponse(f"/submissions/{sid}", status_code=303)

    return app
