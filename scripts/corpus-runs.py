#!/usr/bin/env python3
"""Every named corpus run (not the regression cases, not surface-only
parameter sets) as one line: NAME PARAMS LAMBDA_REL RHO TIME_LIMIT KIND SOURCE,
KIND "cad" with the model's path or "gen" with the generator's arguments.
With CASES "regression": the kept counterexamples instead (KIND "file", the
case's .psc.json, at each lambda its replay meshes). With --cases: one line
per named case, NAME KIND SOURCE, KIND "cad" (a path) or "gen".
Usage: corpus-runs.py [--cases] MANIFEST CAD_DIR [CASE,CASE...|regression]"""
import glob
import json
import os
import sys

args = sys.argv[1:]
per_case = args[:1] == ["--cases"]
if per_case:
    args = args[1:]
manifest, cad = args[:2]
only = args[2] if len(args) > 2 else ""
if only == "regression":
    for f in sorted(glob.glob(os.path.join(os.path.dirname(manifest), "regression", "*.case.json"))):
        c = json.load(open(f))
        o = c.get("options", {})
        for h in range(o.get("halvings", 0) + 1):
            print(os.path.basename(f)[:-10], f"h{h}", o["lambda_rel"] / 2**h, 2.0, o.get("time_limit_s", 60),
                  "file", f[:-10] + ".psc.json")
    sys.exit(0)
m = json.load(open(manifest))
defaults = m.get("defaults", {})
wanted = set(only.split(",")) if only else None
for c in m["cases"]:
    if "regression" in c.get("tags", []) or c.get("mesh_command"):
        continue
    if wanted and c["name"] not in wanted:
        continue
    s = c["source"]
    if "cad" in s:
        src = "cad " + f"{cad}/{s['cad']}"
    else:
        sets = " ".join(f"--set {k}={v}" for k, v in s.get("set", {}).items())
        src = "gen " + f"{s['generator']} --seed {s.get('seed', 1)} {sets}".strip()
    if per_case:
        print(c["name"], src)
        continue
    for p in c["params"]:
        if p.get("surface_only"):
            continue
        limit = p.get("time_limit_s", defaults.get("time_limit_s", 240))
        rho = p.get("rho", defaults.get("rho", 2.0))
        print(c["name"], p["name"], p["lambda_rel"], rho, limit, src)
