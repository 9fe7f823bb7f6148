#!/usr/bin/env python3
"""Gathers the Google Benchmark JSON files of one scripts/bench run into one table: a row per model size, a
column per stage (time of the fastest repetition, its throughput and the peak memory it added), the ratios
against the floor and Coin3D, and the status of each goal of issue 8. Usage: bench_table.py RESULT.json..."""

import json
import re
import sys

SIZES = [10_000, 100_000, 1_000_000, 3_000_000]
UNIT_MS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}

# (column, benchmark name, throughput kind)
STAGES = [
    ("read (floor)", "BM_Floor", "MB"),
    ("parse", "BM_Parse", "MB"),
    ("flatten", "BM_Flatten", "MB"),
    ("load", "BM_Load", "MB"),
    ("Coin3D", "BM_CoinLoad", "MB"),
    ("upload", "BM_Upload", "V"),
    ("first frame", "BM_FirstFrame", "V"),
    ("frame", "BM_Frame", "V"),
    ("moving frame", "BM_InteractiveFrame", "V"),
    ("frame at rest", "BM_MarkerFrame", "V"),
    ("camera stops: full picture after", "BM_CameraStops", "V"),
    ("pick", "BM_Pick", "V"),
    ("suggestion update", "BM_SuggestAfterAccept", "V"),
]


def load(paths):
    """The fastest repetition of every benchmark, by (name, size); its longest_frame_ms and first_load_ms are the
    largest of every repetition's, since those counters are worst cases."""
    best = {}
    longest = {}
    for path in paths:
        try:
            with open(path) as f:
                data = json.load(f)
        except (OSError, ValueError) as e:
            print(f"(skipped {path}: {e})", file=sys.stderr)
            continue
        for b in data.get("benchmarks", []):
            if b.get("run_type") == "aggregate" or b.get("error_occurred"):
                continue
            parts = b["run_name"].split("/") if "run_name" in b else b["name"].split("/")
            name = parts[0]
            size = int(parts[1]) if len(parts) > 1 and parts[1].isdigit() else 0
            b["ms"] = b["real_time"] * UNIT_MS[b.get("time_unit", "ns")]
            key = (name, size)
            for counter in ("longest_frame_ms", "first_load_ms"):
                if counter in b:
                    longest.setdefault(key, {})[counter] = max(longest.get(key, {}).get(counter, 0.0), b[counter])
            if key not in best or b["ms"] < best[key]["ms"]:
                best[key] = b
    for key, counters in longest.items():
        best[key].update(counters)
    return best


def fmt_ms(ms):
    if ms >= 100:
        return f"{ms:.0f} ms"
    if ms >= 1:
        return f"{ms:.1f} ms"
    return f"{ms:.2f} ms"


def cell(b, kind):
    if b is None:
        return "-"
    parts = [fmt_ms(b["ms"])]
    if kind == "MB" and b.get("bytes_per_second"):
        parts.append(f"{b['bytes_per_second'] / 1e6:.0f} MB/s")
    elif b.get("items_per_second"):
        rate = b["items_per_second"] / 1e6
        parts.append(f"{rate:.0f} Mv/s" if rate >= 10 else f"{rate:.2g} Mv/s")
    if "peak_B_per_vertex" in b:
        parts.append(f"+{b['peak_B_per_vertex']:.0f} B/v")
    return "<br>".join(parts) if "--html" in sys.argv else ", ".join(parts)


def label(size):
    return f"{size // 1_000_000}M" if size % 1_000_000 == 0 else f"{size // 1000}k"


def main():
    paths = [a for a in sys.argv[1:] if not a.startswith("--")]
    best = load(paths)
    get = lambda name, size: best.get((name, size))

    print("Times are the fastest of the repetitions; MB/s of the file, Mv/s = million vertices per second;")
    print("+B/v = peak resident memory the stage added, per vertex. Pick: a shuffled point cloud of that size.")
    print()
    header = ["size", "file", "vertices"] + [s[0] for s in STAGES]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for size in SIZES:
        if not any(get(s[1], size) for s in STAGES):
            continue
        ref = get("BM_Load", size) or get("BM_Flatten", size) or get("BM_Upload", size)
        file_mb = f"{ref['file_MB']:.0f} MB" if ref and "file_MB" in ref else "-"
        vertices = f"{ref['vertices']:,.0f}" if ref and "vertices" in ref else "-"
        row = [label(size), file_mb, vertices] + [cell(get(s[1], size), s[2]) for s in STAGES]
        print("| " + " | ".join(row) + " |")
    print()

    # Resident memory: the whole process per vertex, and the model's part of it, measured as the growth over
    # the 10k run (each size runs in a fresh process): what one more vertex costs, without the fixed
    # ~170 MB of Mesa, LLVM and the multisampled frame buffers.
    small = get("BM_ResidentWithModelShown", SIZES[0])

    def marginal(r):
        if not r or not small or r is small or r["vertices"] <= small["vertices"]:
            return None
        return (r["rss_MB"] - small["rss_MB"]) * 1e6 / (r["vertices"] - small["vertices"])

    print("| size | load / floor | load / floor, alternated (fastest; medians) | parse / floor | flatten / floor | Coin3D / load | pick / transform pass |"
          " suggestion update / nearest-vertex pass | resident: process B/vertex (MB), model B/vertex | triangles |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for size in SIZES:
        floor, load_, parse, flat = (get(n, size) for n in ("BM_Floor", "BM_Load", "BM_Parse", "BM_Flatten"))
        coin, rss, frame = get("BM_CoinLoad", size), get("BM_ResidentWithModelShown", size), get("BM_Frame", size)
        if not (floor or load_ or rss):
            continue
        ratio = lambda a, b: f"{a['ms'] / b['ms']:.2f}" if a and b else "-"
        m = marginal(rss)
        resident = (f"{rss['rss_B_per_vertex']:.0f} ({rss['rss_MB']:.0f} MB)" + (f", {m:.0f}" if m is not None else "")
                    if rss else "-")
        if rss and "scene_B_per_vertex" in rss:
            resident += (f"; scene {rss['scene_B_per_vertex']:.0f} + GL buffers {rss['gl_B_per_vertex']:.0f}"
                         f" + after the first frame {rss['frame_B_per_vertex']:.0f}")
        tris = f"{frame['triangles']:,.0f}" if frame and "triangles" in frame else "-"
        pick, passes = get("BM_Pick", size), get("BM_TransformPass", size)
        suggest, nearest = get("BM_SuggestAfterAccept", size), get("BM_NearestVertexPass", size)
        pair = get("BM_LoadVsFloor", size)
        alternated = f"{pair['fastest_ratio']:.2f}; {pair['median_ratio']:.2f}" if pair else "-"
        print(f"| {label(size)} | {ratio(load_, floor)} | {alternated} | {ratio(parse, floor)} | {ratio(flat, floor)} | "
              f"{ratio(coin, load_)} | {ratio(pick, passes)} | {ratio(suggest, nearest)} | {resident} | {tris} |")
    print()

    goals = []

    def goal(text, ok, figure):
        status = "-" if ok is None else ("met" if ok else "NOT MET")
        goals.append((text, status, figure))

    # Load against the floor from BM_LoadVsFloor, which alternates them iteration by iteration (the machine's speed
    # drifts between BM_Floor's minute and BM_Load's); BM_Floor and BM_Load only where it did not run.
    for size in (1_000_000, 3_000_000):
        pair = get("BM_LoadVsFloor", size)
        if pair:
            goal(f"load (parse + flatten) no slower than the floor, {label(size)}", pair["fastest_ratio"] <= 1.0,
                 f"{pair['fastest_ratio']:.2f} x floor ({fmt_ms(pair['load_ms'])} / {fmt_ms(pair['floor_ms'])}, "
                 f"alternated; medians {pair['median_ratio']:.2f} x; the first load of the process "
                 f"{fmt_ms(pair['first_load_ms'])})")
            continue
        f, l = get("BM_Floor", size), get("BM_Load", size)
        goal(f"load (parse + flatten) no slower than the floor, {label(size)}", (l["ms"] <= f["ms"]) if f and l else None,
             f"{l['ms'] / f['ms']:.2f} x floor ({fmt_ms(l['ms'])} / {fmt_ms(f['ms'])})" if f and l else "not measured")
    for size in (1_000_000, 3_000_000):
        c, l = get("BM_CoinLoad", size), get("BM_Load", size)
        goal(f"load at least 3x faster than Coin3D, {label(size)}", (c["ms"] >= 3 * l["ms"]) if c and l else None,
             f"{c['ms'] / l['ms']:.1f}x ({fmt_ms(c['ms'])} / {fmt_ms(l['ms'])})" if c and l else "not measured")
    l, ff = get("BM_Load", 1_000_000), get("BM_FirstFrame", 1_000_000)
    goal("1M vertices loaded and first frame shown under 2 s", (l["ms"] + ff["ms"] < 2000) if l and ff else None,
         f"{fmt_ms(l['ms'] + ff['ms'])} (load {fmt_ms(l['ms'])} + first frame {fmt_ms(ff['ms'])})" if l and ff
         else "not measured")
    p, tp = get("BM_Pick", 1_000_000), get("BM_TransformPass", 1_000_000)
    goal("pick and hover under 2 ms at 1M vertices", (p["ms"] < 2) if p else None,
         (fmt_ms(p["ms"]) + (f" ({p['ms'] / tp['ms']:.2f} x one transform pass, {fmt_ms(tp['ms'])})" if tp else ""))
         if p else "not measured")
    # The 2M-triangle face: the 1M-vertex model. A frame while the camera moves (coarse triangles, single-sampled),
    # a frame at rest that only changes the markers (the kept scene layer), and the frames drawn once the camera
    # stops, until the full-quality picture is finished (the progressive frame: its longest frame counts).
    empty = get("BM_EmptyFrame", 0)
    two_million = lambda name: next((b for b in (get(name, s) for s in SIZES) if b and b.get("triangles", 0) >= 1.9e6),
                                    None)
    for name, what in (("BM_InteractiveFrame", "while the camera moves"), ("BM_MarkerFrame", "at rest, markers changing")):
        fr = two_million(name)
        goal(f"a solid frame of a 2M-triangle face under 50 ms (OSMesa, 1280x800), {what}",
             (fr["ms"] < 50) if fr else None,
             (f"{fmt_ms(fr['ms'])} at {fr['triangles'] / 1e6:.2f}M triangles"
              + (f" ({fr['ms'] / empty['ms']:.1f} x an empty frame, {fmt_ms(empty['ms'])})" if empty else ""))
             if fr else "not measured")
    stop, whole = two_million("BM_CameraStops"), two_million("BM_Frame")
    goal("a solid frame of a 2M-triangle face under 50 ms (OSMesa, 1280x800), once the camera stops, until the "
         "full-quality picture is shown", (stop["longest_frame_ms"] < 50) if stop else None,
         (f"longest frame {fmt_ms(stop['longest_frame_ms'])} of {stop['frames']:.0f}; the full picture after "
          f"{fmt_ms(stop['ms'])}" + (f" ({stop['ms'] / whole['ms']:.2f} x one whole frame, {fmt_ms(whole['ms'])})"
                                      if whole else "")) if stop else "not measured")
    for size in (1_000_000, 3_000_000):
        r = get("BM_ResidentWithModelShown", size)
        m = marginal(r)
        own = r["scene_B_per_vertex"] + r["gl_B_per_vertex"] if r and "scene_B_per_vertex" in r else None
        goal(f"resident memory with the model shown under 200 B/vertex, {label(size)}: fdpedit's data (scene + GL)",
             (own < 200) if own is not None else None,
             f"{own:.0f} B/vertex; with llvmpipe's frame data {m:.0f}, whole process "
             f"{r['rss_B_per_vertex']:.0f} B/vertex ({r['rss_MB']:.0f} MB)" if own is not None and m is not None
             else "not measured")
    e, i = get("BM_EditorFirstFrame", 0), get("BM_FdptoolInfo", 0)
    goal("the editor starts and shows the demo face under 1 s", (e["ms"] < 1000) if e else None,
         (f"{fmt_ms(e['ms'])}" + (f" ({e['ms'] / i['ms']:.1f} x fdptool info, {fmt_ms(i['ms'])})" if i else ""))
         if e else "not measured")

    print("| goal | status | figure |")
    print("|---|---|---|")
    for text, status, figure in goals:
        print(f"| {text} | {status} | {figure} |")


if __name__ == "__main__":
    main()
