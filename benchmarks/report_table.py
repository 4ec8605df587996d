#!/usr/bin/env python3
"""Markdown table of ipvf runs from their report.json files: python3 benchmarks/report_table.py OUT_DIR.

OUT_DIR holds one folder per mesh, as benchmarks/shared_meshes.sh (IPVF_OUT=...) or ipvf_batch leave them."""
import json, os, glob, sys
d = sys.argv[1]
order = sorted(glob.glob(d + "/*/report.json"))
print("| mesh | faces | input | iterations | seconds | singularities (index sum) | flips | Poisson mean | Poisson max | seam mismatch | met | ended by |")
print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---|---|")
for p in order:
    r = json.load(open(p)); i = r["integration"]; res = r["result"]; inp = r["inputs"]
    dm = [x for x in inp["constraints_dmat"].split(",") if x]
    src = os.path.basename(inp["constraints"] or (dm[-1] if dm else "") or inp["init_field"]) or "none"
    print(f"| {os.path.basename(inp['mesh'])} | {r['mesh']['faces']} | {src} | {res['iterations']} | {res['total_seconds']:.1f} | "
          f"{i['singularities']} ({i['singularity_index_sum']:g}) | {i['flipped_faces']} | {i['poisson_mean']:.2e} | "
          f"{i['poisson_max']:.2e} | {i['seam_mismatch']:.1e} | {'yes' if r['stopping_test']['met'] else 'NO'} | {r['stopping_test']['ended_by']} |")
