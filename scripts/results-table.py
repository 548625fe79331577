#!/usr/bin/env python3
"""README's Results tables from a `delpsc bench` run's bench.json.

usage: scripts/results-table.py OUT/bench.json [corpus/manifest.json]
       scripts/results-table.py --speed OUT/bench.json

Prints two Markdown tables: per class of input, how many runs (case and
size) of each tool keep every check; then per case, each tool's verdict at
every size (in the order of --lambda-rel) and its smallest dihedral angle at
the finest size. "keeps": every check passed; "fails X": the failing checks
(vert, man, bd, top, tbp); "no mesh": the tool made none.

--speed: per case and size, DelPSC's and cgal's vertices, seconds, peak
memory and microseconds per vertex, DelPSC's vertices per second over
cgal's (whole, and its refinement alone), and its share of the
rt3-ceiling's rate.
"""
import json
import sys

SHORT = {"vertices": "vert", "manifold": "man", "boundary": "bd", "topology": "top", "tbp": "tbp"}
# The classes of the benchmark, first tag that matches wins.
CLASSES = [("cad", "CAD"), ("small-angle", "small angles"), ("non-manifold", "non-manifold"),
           ("smooth", "smooth"), ("polyhedral", "polyhedral")]


def verdict(row):
    if row.get("status") != "ok":
        return "no mesh"
    checks = row.get("verify")
    if not isinstance(checks, dict):
        return "not verified"
    failing = sorted(SHORT.get(k, k) for k, v in checks.items() if v == "fail")
    undecided = sorted(SHORT.get(k, k) for k, v in checks.items() if v == "undecided")
    if failing:
        return "fails " + " ".join(failing)
    return "undecided " + " ".join(undecided) if undecided else "keeps"


def case_class(name, manifest):
    for case in manifest.get("cases", []):
        if case["name"] == name:
            for tag, label in CLASSES:
                if tag in case.get("tags", []):
                    return label
    return "other"


def speed(bench):
    by = {(r["case"], r["lambda_rel"], r["tool"]): r for r in bench["rows"] if r.get("status") == "ok"}
    runs = []
    for r in bench["rows"]:
        if (r["case"], r["lambda_rel"]) not in runs:
            runs.append((r["case"], r["lambda_rel"]))
    print("| case | lambda_rel | delpsc vertices | s | MiB | us/v | cgal vertices | s | MiB | us/v "
          "| DelPSC / cgal (v/s) | refinement / cgal | share of rt3-ceiling |")
    print("|---|---|" + "---|" * 11)
    for c, l in runs:
        d, g, t = by.get((c, l, "delpsc")), by.get((c, l, "cgal")), by.get((c, l, "rt3-ceiling"))
        if not d:
            continue
        cells = [c, f"{l:g}"]
        for r in (d, g):
            if r:
                cells += [f"{r['vertices']:,}", f"{r['mesh_seconds']:.1f}", f"{r['peak_rss_kb'] / 1024:.0f}",
                          f"{1e6 * r['mesh_seconds'] / r['vertices']:.0f}"]
            else:
                cells += ["-"] * 4
        rate = lambda r, s: r["vertices"] / max(1e-9, s)
        whole = d["mesh_seconds"]
        refine = whole - d.get("optimise_seconds", 0)
        cells.append(f"{rate(d, whole) / rate(g, g['mesh_seconds']):.2f}" if g else "-")
        cells.append(f"{rate(d, refine) / rate(g, g['mesh_seconds']):.2f}" if g else "-")
        cells.append(f"{100 * rate(d, whole) / rate(t, t['mesh_seconds']):.1f}%" if t else "-")
        print("| " + " | ".join(cells) + " |")


def main():
    if sys.argv[1] == "--speed":
        speed(json.load(open(sys.argv[2])))
        return
    bench = json.load(open(sys.argv[1]))
    manifest = json.load(open(sys.argv[2] if len(sys.argv) > 2 else "corpus/manifest.json"))
    rows = [r for r in bench["rows"] if r["tool"] != "rt3-ceiling"]
    tools, cases, sizes = [], [], []
    for r in rows:
        for seq, x in ((tools, r["tool"]), (cases, r["case"]), (sizes, r["lambda_rel"])):
            if x not in seq:
                seq.append(x)
    by = {(r["case"], r["lambda_rel"], r["tool"]): r for r in rows}
    finest = min(sizes)

    classes = []
    for c in cases:
        if case_class(c, manifest) not in classes:
            classes.append(case_class(c, manifest))
    print("| class | runs | " + " | ".join(tools) + " |")
    print("|---|---|" + "---|" * len(tools))
    for k in classes:
        mine = [c for c in cases if case_class(c, manifest) == k]
        runs = [(c, s) for c in mine for s in sizes]
        cells = []
        for t in tools:
            kept = sum(1 for c, s in runs if (c, s, t) in by and verdict(by[(c, s, t)]) == "keeps")
            cells.append(f"{kept} of {len(runs)}")
        print(f"| {k} ({len(mine)} cases) | {len(runs)} | " + " | ".join(cells) + " |")
    print()
    print("| case | class | " + " | ".join(tools) + " |")
    print("|---|---|" + "---|" * len(tools))
    for c in cases:
        cells = []
        for t in tools:
            vs = [verdict(by[(c, s, t)]) if (c, s, t) in by else "not run" for s in sizes]
            text = f"{vs[0]} ×{len(vs)}" if len(set(vs)) == 1 else " / ".join(vs)
            fine = by.get((c, finest, t), {})
            angle = fine.get("quality", {}).get("min_dihedral_deg")
            if fine.get("status") == "ok" and isinstance(angle, (int, float)) and fine.get("tetrahedra", 0) > 0:
                text += f", {angle:.1f}°"
            cells.append(text)
        print(f"| {c} | {case_class(c, manifest)} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
