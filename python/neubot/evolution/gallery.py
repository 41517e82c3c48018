"""What a MAP-Elites run's folder shows of its archive: elites.csv (every elite), curves.csv (coverage,
QD-score and best speed per batch) and the gallery elites.html, one card per elite (fittest first: its
descriptors, speeds and shape), each of the `top` fittest linking to its 3D page elites/eliteID.html
(neubot.viz.save_html; only these need the episode simulated again, so `top` bounds the time it takes)."""

from __future__ import annotations

import csv
import html
import io
import math
from pathlib import Path

from neubot._io import write_text_atomic
from neubot.evolution.genome.tree import TreeGenome, shape
from neubot.evolution.map_elites import CURVES, MapElites

_STYLE = (
    "body{font-family:sans-serif;margin:1.5em;background:#f6f7f9}"
    ".cards{display:grid;grid-template-columns:repeat(auto-fill,minmax(15em,1fr));gap:.8em}"
    ".card{background:#fff;border:1px solid #ccd;border-radius:6px;padding:.6em .8em;font-size:90%}"
    ".card h3{margin:.1em 0 .4em;font-size:105%}.shape{font-family:monospace;word-break:break-all}"
    "td{padding:0 .6em 0 0}"
)


def _number(v) -> str:
    return "" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.4g}"


def _cell(v) -> str:
    return "" if v is None else repr(v)


def _csv(rows: list[list]) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(rows)
    return buf.getvalue()


def _shape(me: MapElites, genes) -> str:
    return shape(genes) if isinstance(me.genome, TreeGenome) else ""


def write(me: MapElites, out, top: int = 12, name: str = "", film_sample: float = 0.25) -> list[Path]:
    """elites.csv and curves.csv into `out`, and with top > 0 the gallery and its top 3D pages."""
    out = Path(out)
    elites = me.elites()
    names = list(me.measured)
    listed: list[list] = [["rank", "id", "batch", "fitness", "speed_xy", "speed", "modules", "shape", *names]]
    for rank, e in enumerate(elites, start=1):
        o = e.outcome
        speeds = [repr(o.speed_xy), repr(o.speed)] if o else ["", ""]
        values = [repr(e.descriptors[n]) for n in names]
        listed.append(
            [rank, e.id, e.generation, repr(e.fitness), *speeds, o.modules if o else "", _shape(me, e.genes), *values]
        )
    written = [write_text_atomic(out / "elites.csv", _csv(listed))]  # (a shape holds commas: quoted)
    curves: list[list] = [["batch", *CURVES]]
    curves += [[k, *(_cell(me.curves[c][k]) for c in CURVES)] for k in range(me.generation)]
    written.append(write_text_atomic(out / "curves.csv", _csv(curves)))
    if top <= 0:
        return written
    from neubot import viz  # neubot[viz], only when views are asked for

    cards = []
    for rank, e in enumerate(elites, start=1):
        o = e.outcome
        title = f"#{rank} individual {e.id}"
        if rank <= top:
            film = me.simulate(e, sample_every=film_sample)
            page = viz.save_html(film, out / "elites" / f"elite{e.id}.html", title=f"{name}: {title}")
            written.append(page)
            title = f'<a href="elites/{page.name}">{title}</a>'
        rows = [("fitness", _number(e.fitness)), ("horizontal m/min", _number(o.speed_xy if o else None))]
        rows += [(n, _number(v)) for n, v in e.descriptors.items()]
        table = "".join(f"<tr><td>{html.escape(k)}</td><td>{v}</td></tr>" for k, v in rows)
        cards.append(
            f'<div class="card"><h3>{title}</h3><table>{table}</table>'
            f'<div class="shape">{html.escape(_shape(me, e.genes))}</div></div>'
        )
    s = me.stats()
    page_title = html.escape(f"{name + ': ' if name else ''}{s['elites']} elites, coverage {s['coverage']:.1%}")
    text = (
        f"<!doctype html><html><head><meta charset='utf-8'><title>{page_title}</title><style>{_STYLE}</style>"
        f"</head><body><h1>{page_title}</h1><p>{s['evaluations']} evaluations; QD-score {s['qd_score']:.4g}; "
        f"{s['forbidden']} forbidden, {s['failed']} failed. Axes: {html.escape(', '.join(me.options.descriptors))}. "
        f"The {min(top, len(elites))} fittest open their 3D view.</p><div class='cards'>{''.join(cards)}</div>"
        "</body></html>\n"
    )
    written.append(write_text_atomic(out / "elites.html", text))
    return written
