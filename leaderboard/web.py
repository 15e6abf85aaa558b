"""The leaderboard web app (FastAPI): pages, upload form and JSON API over :class:`~leaderboard.storage.Store`.

Routes:

* ``GET /``: one board per protocol (best first, SR with its scene-bootstrap interval; click a column header to
  sort), with a line on what each score means.
* ``GET /submissions/{id}``: status, scores, per-scene results and the SR-vs-SS_global plot (inline SVG).
* ``GET /submit``, ``POST /submit``: the upload form (file + token field; browsers cannot send a bearer header).
* ``POST /api/submissions``: multipart field ``file`` (the ``.tar.gz``), optional form field ``protocol``,
  header ``Authorization: Bearer TOKEN``; 201 ``{"id", "status", "url"}``; 401 without or with a wrong token;
  400 (or 413 when too large) with ``{"detail": reason}`` for a refused submission.
* ``GET /api/leaderboard[?protocol=ID]``: ranked entries as JSON.
* ``GET /api/submissions``: every submission (id, name, protocol, status, reason, submitted_at), newest first.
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

from leaderboard.errors import LeaderboardError, ProtocolError, StorageError, SubmissionError
from leaderboard.protocol import PROTOCOLS, SECRET_ENV, get_protocol
from leaderboard.sandbox import isolation
from leaderboard.storage import Store, to_json
from leaderboard.submission import MAX_ARCHIVE_BYTES, validate_archive
from leaderboard.worker import WorkerPool
from metrics.leaderboard_scores import PRIMARY_SCORE, TIE_BREAK, sr_interval

__all__ = ["create_app"]

_CSP = ("default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; form-action 'self';"
        " frame-ancestors 'none'; base-uri 'none'")  # fmt: skip
_CSS = """body{font-family:sans-serif;margin:2em;max-width:72em}table{border-collapse:collapse}
td,th{border:1px solid #ccc;padding:.3em .6em;text-align:right}th{cursor:pointer;background:#eee}
td.l,th.l{text-align:left}.failed{color:#b00}.done{color:#070}"""
_JS = """document.querySelectorAll('table.sortable th').forEach(th => th.addEventListener('click', () => {
  const i = th.cellIndex;  // the column within this table (a page holds one board per protocol)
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


def _plot(scenes: list[dict[str, Any]], reference: str) -> str:
    """Inline SVG scatter of SR (y) against SS_global to the reference scene (x), one point per scene coloured by
    tier, with ticks every 0.2 on both axes, axis titles and a legend outside the plotting area."""
    w, h, left, right, top, bottom = 520, 320, 56, 130, 16, 48
    pw, ph = w - left - right, h - top - bottom

    def px(v: float) -> float:
        return left + v * pw

    def py(v: float) -> float:
        return top + (1 - v) * ph

    parts = [f'<rect x="{left}" y="{top}" width="{pw}" height="{ph}" fill="#fff" stroke="#000"/>']
    for i in range(6):
        v = i / 5
        parts.append(f'<line x1="{px(v):.1f}" y1="{top + ph}" x2="{px(v):.1f}" y2="{top + ph + 5}" stroke="#000"/>'
                     f'<text x="{px(v):.1f}" y="{top + ph + 18}" text-anchor="middle" font-size="12">{v:.1f}</text>'
                     f'<line x1="{left - 5}" y1="{py(v):.1f}" x2="{left}" y2="{py(v):.1f}" stroke="#000"/>'
                     f'<text x="{left - 8}" y="{py(v) + 4:.1f}" text-anchor="end" font-size="12">{v:.1f}</text>')
        if 0 < i < 5:
            parts.append(f'<line x1="{px(v):.1f}" y1="{top}" x2="{px(v):.1f}" y2="{top + ph}" stroke="#eee"/>'
                         f'<line x1="{left}" y1="{py(v):.1f}" x2="{left + pw}" y2="{py(v):.1f}" stroke="#eee"/>')
    parts.append(f'<text x="{left + pw / 2}" y="{h - 8}" text-anchor="middle" font-size="13">SS_global to the '
                 f"reference scene {_e(reference)}</text>"
                 f'<text x="14" y="{top + ph / 2}" transform="rotate(-90 14 {top + ph / 2})" text-anchor="middle" '
                 'font-size="13">success rate (SR)</text>')  # fmt: skip
    tiers = sorted({s["tier"] for s in scenes}, key=lambda t: (_TIER_ORDER.get(t, 9), t))
    for s in scenes:
        if s["ss_global"] is None or math.isnan(s["ss_global"]) or math.isnan(s["sr"]):
            continue
        colour = _TIER_COLOURS[tiers.index(s["tier"]) % len(_TIER_COLOURS)]
        parts.append(f'<circle cx="{px(s["ss_global"]):.1f}" cy="{py(s["sr"]):.1f}" r="4.5" fill="{colour}" '
                     f'fill-opacity="0.8"><title>{_e(s["scene"])} ({_e(s["tier"])}): SS_global '
                     f'{s["ss_global"]:.3f}, SR {s["sr"]:.2f}</title></circle>')  # fmt: skip
    for i, tier in enumerate(tiers):
        y = top + 10 + 18 * i
        parts.append(f'<rect x="{left + pw + 14}" y="{y - 4}" width="9" height="9" '
                     f'fill="{_TIER_COLOURS[i % len(_TIER_COLOURS)]}"/>'
                     f'<text x="{left + pw + 28}" y="{y + 4}" font-size="12">{_e(tier)}</text>')
    head = (f'<svg id="sr-vs-ss" width="{w}" height="{h}" viewBox="0 0 {w} {h}" role="img" '
            'aria-label="SR against SS_global, one point per scene">')
    return f"{head}{''.join(parts)}</svg>"


_TIER_ORDER = {"easy": 0, "medium": 1, "hard": 2, "all": 3}
_TIER_COLOURS = ("#1b9e77", "#d95f02", "#7570b3", "#666666")
SCORE_HELP = {
    "SR": "success rate: the share of episodes that reach the goal (the ranking score); the bracket is a 95 % "
          "bootstrap interval over the protocol's scenes",
    "SPL": "success weighted by path length: shortest path / path driven on a success, 0 on a failure; mean over "
           "episodes",
    "BARN": "the BARN challenge's score: on a success, optimal time / clip(time, 4x, 8x optimal time), 0 otherwise "
            "(at most 0.25)",
    "collision": "share of episodes that end in a collision",
    "mean time s": "mean time of the successful episodes, s",
    "transferability": "how well success holds up in scenes unlike the training scene: the normalised area under "
                       "SR against SS_global (Lian & Zhang, Eqs. 16-17) between the reference training scene and "
                       "each test scene; 1 means the policy succeeds everywhere, however dissimilar the scene",
}  # fmt: skip
"""One line per score, shown under the board (and used by the tests to check every column is explained)."""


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


def _protocol_order() -> list[str]:
    """Protocol ids for display: the ranked ``leaderboard-v1`` first, then the other public ones, then the rest."""
    public = set(PROTOCOLS.ids("public"))
    return sorted(PROTOCOLS.ids(), key=lambda p: (p != "leaderboard-v1", p not in public, p))


def create_app(db: str | Path, secret: bytes | None = None, default_protocol: str | None = None,
               worker: bool = True, poll_s: float = 1.0, trusted_code: bool = False,
               evaluators: int = 1) -> FastAPI:  # fmt: skip
    """The web app over the database ``db``; with ``worker``, a background :class:`Worker` evaluates the queue.

    Args:
        db: SQLite file.
        secret: Operator secret for test-split protocols.
        default_protocol: Protocol of uploads that name none, and the form's first choice; default
            ``leaderboard-v1`` with a secret, else ``leaderboard-dev-v1`` (what this server can run).
        worker: Start the evaluation worker with the app.
        poll_s: Worker's queue poll interval, s.
        trusted_code: Evaluate uploads even where no sandbox isolates them (the page marks their scores).
        evaluators: Submissions evaluated side by side, each in its own evaluator process (:class:`WorkerPool`).

    Raises:
        SandboxUnavailable: ``worker`` on a machine where no sandbox isolates, without ``trusted_code``.
        ProtocolError: ``worker`` with a default protocol of hidden episodes (the test split) and no secret.
    """
    default_protocol = get_protocol(default_protocol or ("leaderboard-v1" if secret else "leaderboard-dev-v1")).name
    # what this server can evaluate: protocols of hidden episodes need the operator's secret
    runnable = [p for p in PROTOCOLS.ids() if secret or not worker or not get_protocol(p).needs_secret]
    if default_protocol not in runnable:
        raise ProtocolError(
            f"protocol {default_protocol} draws its episodes from the operator secret, and this server has none: give "
            f"--secret-file FILE (or set {SECRET_ENV}), or serve a public protocol such as --protocol "
            "leaderboard-dev-v1"
        )
    if not isinstance(evaluators, int) or evaluators < 1:
        raise LeaderboardError(f"--evaluators {evaluators!r} must be an integer >= 1")
    if worker:
        isolation(trusted_code)  # refuse to serve strangers' code unisolated before accepting any upload
    store = Store(db)

    @contextlib.asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        if worker:
            app.state.worker = WorkerPool(store, evaluators, secret=secret, poll_s=poll_s, trusted_code=trusted_code,
                                          protocols=None if secret else runnable)  # fmt: skip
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
        if name not in runnable:
            raise HTTPException(400, f"this server cannot evaluate {name}: its episodes come from an operator secret "
                                     f"it does not have; choose one of {', '.join(runnable)}")  # fmt: skip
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

    @app.get("/api/submissions")
    def api_submissions() -> Response:
        return Response(to_json(store.submissions()), media_type="application/json")

    @app.get("/api/submissions/{sid}")
    def api_submission(sid: int) -> Response:  # out-of-range ids are a StorageError, hence 404
        try:
            return Response(to_json(store.submission(sid)), media_type="application/json")
        except StorageError as err:
            raise HTTPException(404, str(err)) from None

    @app.get("/", response_class=HTMLResponse)
    def index(protocol: str | None = None) -> HTMLResponse:
        rows = store.leaderboard(protocol)
        cols = ("rank", "name", "authors", "SR [95 % CI]", "SPL", "BARN", "collision", "mean time s",
                "transferability", "episodes", "sandbox")  # fmt: skip
        head = "".join(f'<th class="{"l" if c in ("name", "authors") else ""}">{_e(c)}</th>' for c in cols)
        known = _protocol_order()
        order = sorted({r["protocol"] for r in rows}, key=lambda p: (known.index(p) if p in known else len(known), p))
        boards = []
        for name in order:
            body = "".join(
                f'<tr><td>{r["rank"]}</td><td class="l"><a href="/submissions/{r["id"]}">{_e(r["name"])}</a></td>'
                f'<td class="l">{_e(", ".join(r["authors"]))}</td>'
                f"<td>{_f(r['sr'])} [{_f(r['sr_low'], 2)}, {_f(r['sr_high'], 2)}]</td><td>{_f(r['spl'])}</td>"
                f"<td>{_f(r['barn'])}</td><td>{_f(r['collision_rate'])}</td><td>{_f(r['mean_time_s'], 1)}</td>"
                f"<td>{_f(r['transferability'])}</td><td>{r['episodes']}</td><td>{_isolation(r['isolation'])}</td></tr>"
                for r in rows if r["protocol"] == name
            )
            try:
                about = get_protocol(name).describe()
            except LeaderboardError:  # a protocol retired since its evaluations
                about = "a protocol this version no longer registers"
            boards.append(f'<h2 id="board-{_e(name)}">{_e(name)}</h2><p class="about">{_e(about)}</p>'
                          f'<table class="sortable board" data-protocol="{_e(name)}"><thead><tr>{head}</tr></thead>'
                          f"<tbody>{body}</tbody></table>")  # fmt: skip
        if not boards:
            boards.append("<p>No evaluated submission yet: <a href='/submit'>submit a policy</a>.</p>")
        recent = "".join(
            f'<li><a href="/submissions/{s["id"]}">#{s["id"]} {_e(s["name"])}</a> ({_e(s["protocol"])}) '
            f'<span class="{_e(s["status"])}">{_e(s["status"])}</span></li>'
            for s in store.submissions()[:20]
        )
        rule = (f"One board per protocol: scores under different protocols are not comparable. Ranked by "
                f"{PRIMARY_SCORE.upper()}; ties broken by {', '.join(TIE_BREAK)}.")  # fmt: skip
        legend = "".join(f"<dt>{_e(k)}</dt><dd>{_e(v)}</dd>" for k, v in SCORE_HELP.items())
        return _page("scenebench leaderboard", f'<p>{_e(rule)}</p>{"".join(boards)}<h2>What the scores mean</h2>'
                     f'<dl id="scores">{legend}</dl><h2>Recent submissions</h2><ul>{recent}</ul>')  # fmt: skip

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
            scenes = s["scenes"]
            low, high = sr_interval([r["sr"] for r in scenes])
            summary = (("SR", f"{_f(ev['sr'])} [{_f(low, 2)}, {_f(high, 2)}]"), ("SPL", _f(ev["spl"])),
                       ("BARN", _f(ev["barn"])), ("collision", _f(ev["collision_rate"])),
                       ("mean time s", _f(ev["mean_time_s"], 1)), ("transferability", _f(ev["transferability"])))
            body += ('<table id="summary"><tbody>' + "".join(
                f'<tr><th class="l" title="{_e(SCORE_HELP[k])}">{_e(k)}</th><td>{v}</td></tr>' for k, v in summary)
                + f"</tbody></table><p>Reference scene {_e(ev['reference_scene'])} &middot; {ev['episodes']} "
                f"episodes &middot; wall {_f(ev['wall_s'], 1)} s &middot; sandbox <span id='isolation'>"
                f"{_isolation(ev['sandbox'].get('isolation', 'root'))}</span></p>")  # fmt: skip
            tier_rows = []
            for tier in sorted({r["tier"] for r in scenes}, key=lambda t: (_TIER_ORDER.get(t, 9), t)):
                mine = [r for r in scenes if r["tier"] == tier]
                n = sum(int(r["episodes"]) for r in mine)
                sr = ev["sr_per_tier"].get(tier, math.nan)
                ss = [r["ss_global"] for r in mine if r["ss_global"] is not None and not math.isnan(r["ss_global"])]
                tier_rows.append(f'<tr><td class="l">{_e(tier)}</td><td>{len(mine)}</td><td>{n}</td><td>{_f(sr)}</td>'
                                 f"<td>{_f(sum(ss) / len(ss) if ss else math.nan)}</td></tr>")
            body += ('<h2>Per difficulty tier</h2><table id="tiers"><thead><tr><th class="l">tier</th><th>scenes</th>'
                     "<th>episodes</th><th>SR</th><th>mean SS_global</th></tr></thead><tbody>"
                     f"{''.join(tier_rows)}</tbody></table>")  # fmt: skip
            rows = "".join(
                f'<tr><td class="l">{_e(r["scene"])}</td><td class="l">{_e(r["tier"])}</td>'
                f"<td>{_f(r['ss_global'])}</td><td>{r['episodes']}</td><td>{_f(r['sr'])}</td><td>{_f(r['spl'])}</td>"
                f"<td>{_f(r['barn'])}</td><td>{_f(r['collision_rate'])}</td></tr>"
                for r in scenes
            )
            body += ("<h2>Success against similarity to the training scene</h2>"
                     f"{_plot(scenes, ev['reference_scene'])}<h2>Per scene</h2>"
                     '<table class="sortable" id="scenes"><thead><tr><th class="l">scene</th><th class="l">tier</th>'
                     "<th>SS_global</th><th>episodes</th><th>SR</th><th>SPL</th><th>BARN</th><th>collision</th></tr>"
                     f"</thead><tbody>{rows}</tbody></table>")  # fmt: skip
        return _page(f"Submission #{sid}: {s['name']}", body, refresh=s["status"] in ("queued", "running"))

    def _form(message: str = "") -> HTMLResponse:
        options = "".join(
            f'<option value="{_e(p)}"{" selected" if p == default_protocol else ""}>{_e(p)}</option>'
            for p in sorted(runnable, key=_protocol_order().index)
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
