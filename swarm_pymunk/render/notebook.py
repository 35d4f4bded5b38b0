"""How Results and sweeps show themselves in Jupyter (`_repr_html_`), and the pandas table.

    result = simulate(load_scenario("scenarios/paper/fig4c-star-repulsion.yaml"))
    result                      # in a notebook: the final figure, the metrics, the video
    summary = run_sweep("scenarios/sweeps/mass-friction.yaml")
    summary                     # summary.md as HTML, its figures embedded
    df = summary.dataframe()    # or sweep.load_table("renders/sweeps/mass-friction")

Everything is embedded as data URIs (a notebook saved and reopened elsewhere still shows
it); a video larger than VIDEO_MAX bytes is linked instead. pandas is optional: without it
`load_table` raises ImportError naming the extra to install.
"""

from __future__ import annotations

import base64
import html
import io
import math
import re
from pathlib import Path
from typing import TYPE_CHECKING, Any

from swarm_pymunk.results.metrics import HEADLINE_METRICS

if TYPE_CHECKING:
    from swarm_pymunk.results.result import Result

__all__ = ["VIDEO_MAX", "load_table", "markdown_html", "result_html"]

VIDEO_MAX = 20_000_000
"""Largest video embedded in a notebook, bytes (a larger one is linked)."""


def _uri(data: bytes, mime: str) -> str:
    return f"data:{mime};base64,{base64.b64encode(data).decode()}"


def _value(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.4g}" if math.isfinite(v) else str(v)
    return "–" if v is None else str(v)


def result_html(result: Result, *, figure: bool = True) -> str:
    """The HTML of a Result: title and status, final figure, metrics table, video if saved."""
    parts = [
        f"<h3>{html.escape(result.scenario.name)}: {html.escape(result.status)}</h3>",
        f"<p>{result.n_robots} robots, {len(result.times)} frames to t = "
        f"{(result.times[-1] if len(result.times) else 0.0):g} s"
        + (f"; {html.escape(result.reason)}" if result.reason else "")
        + "</p>",
    ]
    if figure and len(result.times):
        parts.append(_final_png(result))
    keys = [k for k in HEADLINE_METRICS if k in result.metrics]
    keys += sorted(k for k in result.metrics if k not in HEADLINE_METRICS)
    rows = "".join(
        f"<tr><td>{html.escape(k)}</td><td>{html.escape(_value(result.metrics[k]))}</td></tr>"
        for k in keys
    )
    parts.append(f"<table><tr><th>metric</th><th>value</th></tr>{rows}</table>")
    parts.append(_video(getattr(result, "directory", None)))
    return "<div>" + "".join(parts) + "</div>"


def _final_png(result: Result) -> str:
    try:
        from swarm_pymunk.render.figures import final_figure
    except ImportError as exc:  # pragma: no cover - matplotlib is a dependency
        return f"<p>(no figure: {html.escape(str(exc))})</p>"
    fig = final_figure(result, dpi=80)
    buf = io.BytesIO()
    fig.canvas.print_png(buf)
    return f'<img alt="final formation" src="{_uri(buf.getvalue(), "image/png")}">'


def _video(directory: Path | None) -> str:
    if directory is None:
        return ""
    for name, mime in (("video.mp4", "video/mp4"), ("video.gif", "image/gif")):
        path = Path(directory) / name
        if not path.exists():
            continue
        if path.stat().st_size > VIDEO_MAX:
            return f'<p><a href="{html.escape(str(path))}">{html.escape(name)}</a></p>'
        src = _uri(path.read_bytes(), mime)
        if mime == "image/gif":
            return f'<img alt="video" src="{src}">'
        return f'<video controls muted loop src="{src}" style="max-width: 100%"></video>'
    return ""


def markdown_html(text: str, base: Path) -> str:
    """Our generated markdown (headings, bullets, tables, images) as HTML, images embedded."""
    out: list[str] = []
    table: list[str] = []
    for line in text.splitlines() + [""]:
        if line.startswith("|"):
            table.append(line)
            continue
        if table:
            out.append(_table(table))
            table = []
        out.append(_line(line, base))
    return "<div>" + "\n".join(x for x in out if x) + "</div>"


def _inline(text: str) -> str:
    text = html.escape(text)
    text = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", text)
    text = re.sub(r"`(.+?)`", r"<code>\1</code>", text)
    return re.sub(r"\[([^\]]+)\]\(([^)]+)\)", r'<a href="\2">\1</a>', text)


def _line(line: str, base: Path) -> str:
    image = re.fullmatch(r"!\[(.*)\]\((.+)\)", line.strip())
    if image:
        path = base / image.group(2)
        if path.exists():
            alt = html.escape(image.group(1))
            src = _uri(path.read_bytes(), "image/png")
            return f'<img alt="{alt}" src="{src}" style="max-width: 100%">'
        return ""
    heading = re.match(r"(#+) (.*)", line)
    if heading:
        level = min(len(heading.group(1)) + 2, 6)
        return f"<h{level}>{_inline(heading.group(2))}</h{level}>"
    if line.startswith("- "):
        return f"<li>{_inline(line[2:])}</li>"
    return f"<p>{_inline(line)}</p>" if line.strip() else ""


def _table(lines: list[str]) -> str:
    rows = [[c.strip() for c in ln.strip().strip("|").split("|")] for ln in lines]
    rows = [r for r in rows if not all(set(c) <= {"-", ":"} for c in r)]
    if not rows:
        return ""
    head = "".join(f"<th>{_inline(c)}</th>" for c in rows[0])
    body = "".join(
        "<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in r) + "</tr>" for r in rows[1:]
    )
    return f"<table><tr>{head}</tr>{body}</table>"


def load_table(path: str | Path) -> Any:
    """A sweep's (or atlas's) results table as a pandas DataFrame, one row per run.

    Args:
        path: the output directory, or its results.csv / results.parquet.

    Raises:
        ImportError: pandas is not installed (the message names the extra).
        FileNotFoundError: there is no results table there.
    """
    try:
        import pandas as pd
    except ImportError:
        raise ImportError(
            "loading a sweep table needs pandas: pip install 'swarm_pymunk[pandas]'"
        ) from None
    p = Path(path)
    if p.is_dir():
        p = p / "results.csv"
    if not p.exists():
        raise FileNotFoundError(f"{p}: no results table (run the sweep first)")
    if p.suffix == ".parquet":
        return pd.read_parquet(p)
    return pd.read_csv(p)
