"""A small SVG line plot (currents over time with event markers) for reports, so a run can
be looked at in any browser without a plotting library."""

from __future__ import annotations

from dataclasses import dataclass
from html import escape

WIDTH, HEIGHT, MARGIN = 900, 420, 60
COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b")


@dataclass(frozen=True, slots=True)
class Series:
    name: str
    points: list[tuple[float, float]]   # (seconds, amperes)


def _ticks(low: float, high: float, count: int = 6) -> list[float]:
    step = (high - low) / (count - 1) if high > low else 1.0
    return [low + i * step for i in range(count)]


def svg_plot(series: list[Series], marks: list[tuple[str, float]], title: str) -> str:
    points = [p for s in series for p in s.points]
    if not points:
        return (f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="80">'
                f'<text x="10" y="40">{escape(title)}: no samples captured</text></svg>')
    t0, t1 = min(t for t, _ in points), max(t for t, _ in points)
    a0, a1 = min(0.0, *(a for _, a in points)), max(0.0, *(a for _, a in points))
    t1, a1 = (t1 if t1 > t0 else t0 + 1), (a1 if a1 > a0 else a0 + 1)

    def x(t: float) -> float:
        return MARGIN + (t - t0) / (t1 - t0) * (WIDTH - 2 * MARGIN)

    def y(a: float) -> float:
        return HEIGHT - MARGIN - (a - a0) / (a1 - a0) * (HEIGHT - 2 * MARGIN)

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" '
           'font-family="sans-serif" font-size="12">',
           '<rect width="100%" height="100%" fill="white"/>',
           f'<text x="{MARGIN}" y="24" font-size="15">{escape(title)}</text>']
    for t in _ticks(t0, t1):
        out.append(f'<line x1="{x(t):.1f}" y1="{MARGIN}" x2="{x(t):.1f}" '
                   f'y2="{HEIGHT - MARGIN}" stroke="#eee"/>'
                   f'<text x="{x(t):.1f}" y="{HEIGHT - MARGIN + 16}" text-anchor="middle">'
                   f'{t * 1000:.0f} ms</text>')
    for a in _ticks(a0, a1):
        out.append(f'<line x1="{MARGIN}" y1="{y(a):.1f}" x2="{WIDTH - MARGIN}" '
                   f'y2="{y(a):.1f}" stroke="#eee"/>'
                   f'<text x="{MARGIN - 6}" y="{y(a) + 4:.1f}" text-anchor="end">{a:.0f} A</text>')
    for i, s in enumerate(series):
        colour = COLOURS[i % len(COLOURS)]
        path = " ".join(f"{x(t):.1f},{y(a):.1f}" for t, a in s.points)
        out.append(f'<polyline fill="none" stroke="{colour}" stroke-width="1.5" '
                   f'points="{path}"/>'
                   f'<text x="{WIDTH - MARGIN + 4}" y="{MARGIN + 16 * i}" fill="{colour}">'
                   f'{escape(s.name)}</text>')
    for i, (label, t) in enumerate(marks):
        out.append(f'<line x1="{x(t):.1f}" y1="{MARGIN}" x2="{x(t):.1f}" '
                   f'y2="{HEIGHT - MARGIN}" stroke="#555" stroke-dasharray="4 3"/>'
                   f'<text x="{x(t) + 3:.1f}" y="{MARGIN + 12 + 14 * i}">{escape(label)}</text>')
    out += [f'<text x="{WIDTH / 2}" y="{HEIGHT - 14}" text-anchor="middle">model time '
            '(merging units\' sample counter)</text>', "</svg>"]
    return "\n".join(out)
