#!/usr/bin/env python3
"""The Pareto plot of bench_surface: triangles against measured error, log-log, as SVG.

    build/bench/bench_surface > surface.txt
    python3 bench/plot_pareto.py surface.txt docs/pareto_surfaces.svg

Reads bench_surface's tables (a title line, a header line starting with "tolerance", then rows
"tolerance triangles time bound surf->mesh mesh->surf"); the measured error of a row is the
larger of the two measured deviations. Writes one polyline per shape with a legend; no
matplotlib (the SVG is written by hand). Reads standard input when the file is "-".
"""
import math
import sys

COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"]


def parse(text):
    """[(title, [(tolerance, triangles, measured_error), ...]), ...] from bench_surface output."""
    shapes, title, rows = [], None, None
    lines = text.splitlines()
    for i, line in enumerate(lines):
        fields = line.split()
        if fields and fields[0] == "tolerance" and i > 0:
            title = lines[i - 1].strip()
            rows = []
            shapes.append((title, rows))
        elif rows is not None and len(fields) == 6:
            try:
                tol, tris, _time, _bound, s2m, m2s = (float(f) for f in fields)
            except ValueError:
                continue
            rows.append((tol, int(tris), max(s2m, m2s)))
    return [(t, r) for t, r in shapes if r]


def short(title):
    """The shape's name: the title up to its first parenthesis."""
    return title.split("(")[0].strip()


def decades(lo, hi):
    return list(range(math.floor(math.log10(lo)), math.ceil(math.log10(hi)) + 1))


def svg(shapes, width=720, height=480):
    left, right, top, bottom = 80, 200, 30, 60
    xs = [r[1] for _, rows in shapes for r in rows]
    ys = [r[2] for _, rows in shapes for r in rows if r[2] > 0]
    xd, yd = decades(min(xs), max(xs)), decades(min(ys), max(ys))
    x0, x1, y0, y1 = xd[0], xd[-1], yd[0], yd[-1]
    pw, ph = width - left - right, height - top - bottom

    def px(v):
        return left + (math.log10(v) - x0) / (x1 - x0) * pw

    def py(v):
        return top + (y1 - math.log10(v)) / (y1 - y0) * ph

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="12">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           f'<rect x="{left}" y="{top}" width="{pw}" height="{ph}" fill="none" stroke="black"/>']
    for d in xd:
        x = px(10.0 ** d)
        out.append(f'<line x1="{x:.1f}" y1="{top}" x2="{x:.1f}" y2="{top + ph}" stroke="#ddd"/>')
        out.append(f'<line x1="{x:.1f}" y1="{top + ph}" x2="{x:.1f}" y2="{top + ph + 5}" stroke="black"/>')
        out.append(f'<text x="{x:.1f}" y="{top + ph + 18}" text-anchor="middle">1e{d}</text>')
    for d in yd:
        y = py(10.0 ** d)
        out.append(f'<line x1="{left}" y1="{y:.1f}" x2="{left + pw}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<line x1="{left - 5}" y1="{y:.1f}" x2="{left}" y2="{y:.1f}" stroke="black"/>')
        out.append(f'<text x="{left - 8}" y="{y + 4:.1f}" text-anchor="end">1e{d}</text>')
    out.append(f'<text x="{left + pw / 2}" y="{height - 15}" text-anchor="middle">triangles</text>')
    out.append(f'<text x="20" y="{top + ph / 2}" text-anchor="middle" '
               f'transform="rotate(-90 20 {top + ph / 2})">measured deviation (max of both ways)</text>')
    for k, (title, rows) in enumerate(shapes):
        colour = COLOURS[k % len(COLOURS)]
        pts = [(px(r[1]), py(r[2])) for r in rows if r[2] > 0]
        out.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>'
                   % (colour, " ".join(f"{x:.1f},{y:.1f}" for x, y in pts)))
        for x, y in pts:
            out.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3" fill="{colour}"/>')
        ly = top + 20 + 22 * k
        out.append(f'<line x1="{left + pw + 15}" y1="{ly}" x2="{left + pw + 40}" y2="{ly}" stroke="{colour}" stroke-width="2"/>')
        out.append(f'<text x="{left + pw + 46}" y="{ly + 4}">{short(title)}</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    text = sys.stdin.read() if argv[1] == "-" else open(argv[1], encoding="utf-8").read()
    shapes = parse(text)
    if not shapes:
        print("plot_pareto.py: no bench_surface tables found in " + argv[1], file=sys.stderr)
        return 1
    with open(argv[2], "w", encoding="utf-8") as f:
        f.write(svg(shapes))
    print(f"plot_pareto.py: {len(shapes)} shapes, {sum(len(r) for _, r in shapes)} points -> {argv[2]}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
