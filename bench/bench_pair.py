#!/usr/bin/env python3
"""Pair-style benchmark: sdpd/melt against LAMMPS's sdpd/taitwater/isothermal.

All three runs use the same periodic simple-cubic lattice (spacing dx = 1 um, units si),
the same Lucy-kernel cutoff h = 3 dx, the same neighbour skin 0.3 dx, the same time step and
the same number of timed steps, so that both styles walk the same half neighbour list:

  (a) sdpd/melt, noise yes, conduction yes      integrator fix sdpd/melt/nve
  (b) sdpd/melt, noise no,  conduction yes      integrator fix sdpd/melt/nve
  (c) sdpd/taitwater/isothermal (the anchor)     integrator fix sph (atom_style sph)

Each run is its own serial `lmp` process (1 MPI rank, OMP_NUM_THREADS=1, no suffix), with a
short warm-up `run` before the timed `run`; each case is repeated (interleaved) and the median
is kept.  Results go to bench/results/pair.json and bench/results/pair.md.

Usage:  build/venv/bin/python bench/bench_pair.py [--n 8000] [--steps 200] [--repeats 3]

The same cases are row 1 of the suite, bench/run.py; both use bench/common.py.
"""

import argparse
import datetime as _dt
import json
import math
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import (BENCH, C0, CV, DT, DX, ETA, H_OVER_DX, KAPPA, LMP, RHO0,  # noqa: E402
                    SKIN_OVER_DX, T0, error_lines, fluid_box_input, in_cutoff_neighbours,
                    lammps_env, machine, parse_log, run_lmp)

CASES = [
    {
        "key": "melt_full",
        "label": "sdpd/melt noise yes conduction yes",
        "anchor": False,
    },
    {
        "key": "melt_nonoise",
        "label": "sdpd/melt noise no conduction yes",
        "anchor": False,
    },
    {
        "key": "taitwater",
        "label": "sdpd/taitwater/isothermal (anchor)",
        "anchor": True,
    },
]


def run_case(lmp, key, nside, warmup, steps, logdir, rep, env):
    inp = logdir / f"in.{key}"
    inp.write_text(fluid_box_input(key, nside, warmup, steps, f"bench_pair.py {key}"))
    log = logdir / f"log.{key}.{rep}"
    r = run_lmp(inp, log, logdir, env, lmp=lmp)
    text = r["text"]
    errs = error_lines(text + r["stdout"])
    if r["rc"] != 0 or errs:
        why = " / ".join(errs) or r["stdout"][-500:]
        raise RuntimeError(f"{key}: lmp failed (rc {r['rc']}): {why}")
    res = parse_log(text, steps)
    res["wall_s"] = r["wall_s"]
    res["maxrss_kib"] = r["maxrss_kib"]
    res["warnings"] = sorted({l.strip() for l in text.splitlines() if l.startswith("WARNING")})
    if not math.isfinite(res["final_temp"]) or res["nonfinite"]:
        raise RuntimeError(f"{key}: temperature is not finite at the end of the run (unstable)")
    return res


def fmt(x, nd=1):
    return f"{x:.{nd}f}"


def markdown(meta, rows):
    m = meta["machine"]
    lines = [
        "# sdpd/melt pair benchmark",
        "",
        f"- Machine: {m['cpu']}, {m['cores']} cores (host {m['host']}, Linux {m['kernel']}); "
        f"1 MPI rank, OMP_NUM_THREADS=1",
        f"- LAMMPS: {meta['lammps_version']} (Release build, -O3); plugin sdpdmeltplugin.so",
        f"- Date: {meta['date']}",
        f"- System: {meta['natoms']} particles, simple-cubic lattice {meta['nside']}^3, dx = "
        f"{DX:g} m, periodic, units si",
        f"- Cutoff h = {H_OVER_DX:g} dx (Lucy kernel, both styles), skin {SKIN_OVER_DX:g} dx, "
        f"dt = {DT:g} s",
        f"- Steps: {meta['steps']} timed (after {meta['warmup']} warm-up), median of "
        f"{meta['repeats']} runs",
        f"- Neighbours/atom (LAMMPS 'Ave neighs/atom', half list, r < h + skin): "
        f"{meta['ave_neighs']:g}; pairs = 'Total # of neighbors' = {meta['pairs']}",
        f"- Of these, {meta['in_cutoff_per_atom']:g}/atom lie strictly inside r < h "
        f"(plus {meta['at_cutoff_per_atom']:g}/atom at r = h, kernel weight 0); ns/pair is per "
        f"listed pair",
        "",
        "| Run | Loop time (s) | Pair time (s) | Pair % | katom-step/s | ns/pair | ratio to anchor (per pair) |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['label']} | {r['loop_s']:.3f} | {r['pair_s']:.3f} | "
            f"{100 * r['pair_s'] / r['loop_s']:.1f} | {fmt(r['katom_step_s'])} | "
            f"{fmt(r['ns_per_pair'])} | {r['ratio_to_anchor']:.2f} |")
    lines.append("")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=8000,
                    help="number of particles (rounded to the nearest cube; default 8000 = 20^3)")
    ap.add_argument("--steps", type=int, default=200, help="timed steps (default 200)")
    ap.add_argument("--warmup", type=int, default=20, help="warm-up steps before the timed run (default 20)")
    ap.add_argument("--repeats", type=int, default=3, help="runs per case; the median is kept (default 3)")
    ap.add_argument("--lmp", default=str(LMP), help="LAMMPS executable")
    ap.add_argument("--out", default=str(BENCH / "results"), help="output folder (default bench/results)")
    args = ap.parse_args()

    nside = max(round(args.n ** (1.0 / 3.0)), 7)   # the box must exceed 2 (h + skin) = 6.6 dx
    outdir = Path(args.out)
    logdir = outdir / "logs"
    logdir.mkdir(parents=True, exist_ok=True)
    env = lammps_env()

    raw = {c["key"]: [] for c in CASES}
    t_start = time.perf_counter()
    for rep in range(args.repeats):          # interleaved, so drifts hit all cases alike
        for c in CASES:
            res = run_case(args.lmp, c["key"], nside, args.warmup, args.steps, logdir, rep, env)
            raw[c["key"]].append(res)
            print(f"[bench] rep {rep + 1}/{args.repeats} {c['key']:13s} loop {res['loop_s']:7.3f} s "
                  f"pair {res['pair_s']:7.3f} s  T_end {res['final_temp']:.1f} K", flush=True)

    first = raw[CASES[0]["key"]][0]
    natoms = first["natoms"]
    pairs = {k: {r["neighbors"] for r in v} for k, v in raw.items()}
    if len({p for s in pairs.values() for p in s}) != 1:
        print(f"[bench] WARNING: neighbour counts differ between styles: {pairs}", file=sys.stderr)
    npairs = first["neighbors"]
    inside, at_h = in_cutoff_neighbours()

    rows = []
    for c in CASES:
        rs = raw[c["key"]]
        loop = statistics.median(r["loop_s"] for r in rs)
        pair = statistics.median(r["pair_s"] for r in rs)
        nb = rs[0]["neighbors"]
        rows.append({
            "key": c["key"],
            "label": c["label"],
            "loop_s": loop,
            "pair_s": pair,
            "neighbors": nb,
            "ave_neighs": rs[0]["ave_neighs"],
            "katom_step_s": natoms * args.steps / loop / 1000.0,
            "ns_per_pair": pair / (nb * args.steps) * 1e9,
            "final_temp_K": [r["final_temp"] for r in rs],
            "neigh_builds": [r["neigh_builds"] for r in rs],
            "raw_loop_s": [r["loop_s"] for r in rs],
            "raw_pair_s": [r["pair_s"] for r in rs],
            "warnings": sorted({w for r in rs for w in r["warnings"]}),
        })
    anchor = next(r for r, c in zip(rows, CASES) if c["anchor"])
    for r in rows:
        r["ratio_to_anchor"] = r["ns_per_pair"] / anchor["ns_per_pair"]

    meta = {
        "machine": machine(),
        "lammps_version": first["lammps_version"],
        "date": _dt.datetime.now().astimezone().isoformat(timespec="seconds"),
        "natoms": natoms,
        "nside": nside,
        "steps": args.steps,
        "warmup": args.warmup,
        "repeats": args.repeats,
        "ave_neighs": first["ave_neighs"],
        "pairs": npairs,
        "in_cutoff_per_atom": inside / 2,
        "at_cutoff_per_atom": at_h / 2,
        "dx_m": DX, "h_m": H_OVER_DX * DX, "skin_m": SKIN_OVER_DX * DX, "dt_s": DT,
        "rho0": RHO0, "c": C0, "eta": ETA, "cv": CV, "kappa": KAPPA, "T0": T0,
        "mpi_ranks": 1, "omp_threads": 1,
        "bench_wall_s": time.perf_counter() - t_start,
    }
    (outdir / "pair.json").write_text(json.dumps({"meta": meta, "rows": rows}, indent=2) + "\n")
    md = markdown(meta, rows)
    (outdir / "pair.md").write_text(md)
    print()
    print(md)
    for r in rows:
        for w in r["warnings"]:
            print(f"[bench] {r['key']}: {w}", file=sys.stderr)
    print(f"[bench] wrote {outdir / 'pair.json'} and {outdir / 'pair.md'} "
          f"({meta['bench_wall_s']:.0f} s)")


if __name__ == "__main__":
    main()
