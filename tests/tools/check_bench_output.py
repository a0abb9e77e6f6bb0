#!/usr/bin/env python3
"""Checks what `facet-bench --quick --out DIR` wrote: exact CSV headers, rows for every backend, the JSON and the
images; with --skip, what `facet-bench --quick --skip` wrote: skip.csv's header, every case on
every backend, and the static scene uploading nothing; renderer.csv's header, both lattice cases on both backends and consistent
per-object figures. Usage: check_bench_output.py [--skip] DIR"""
import csv
import json
import pathlib
import sys

RESULTS_HEADER = ("scene,backend,aa,variant,width,height,cpu_ms_median,cpu_ms_p95,gpu_ms_median,rmse,psnr_db,"
                  "max_abs_err,edge_rmse,interior_rmse")
OVERHEAD_HEADER = "backend,draws,nofrag,variant,facet_ms,raw_ms,ratio"
OVERHEAD_VARIANTS = {"opengl": {"gl-uniform", "gl-buffer-range"}, "vulkan": {"vk-push-constants"}}
SKIP_HEADER = "case,backend,p,frame_ms,limit_ms,ratio,binds_per_frame,bytes_uploaded_per_frame"
SKIP_CASES = {"cull", "nocull", "minimal_variant", "full_variant", "static_upload", "transmission"}
LIT_VARIANTS = {"default", "prefilter-16", "no-shadows", "shadow-512"}
RENDERER_HEADER = ("case,backend,objects,unique_meshes,instanced,gpu_culling,cpu_ms_median,gpu_ms_median,draw_calls,"
                   "renderer_us_per_object,rhi_us_per_draw,ratio")


def rows(path, header):
    lines = path.read_text().splitlines()
    if not lines or lines[0] != header:
        sys.exit(f"{path}: the header is {lines[:1]}, expected {header!r}")
    return list(csv.DictReader(lines))


def check_skip(out):
    skip = rows(out / "skip.csv", SKIP_HEADER)
    for backend in ("opengl", "vulkan"):
        cases = {r["case"] for r in skip if r["backend"] == backend}
        if cases != SKIP_CASES:
            sys.exit(f"skip.csv: {backend} has cases {sorted(cases)}, expected {sorted(SKIP_CASES)}")
    for r in skip:
        if r["case"] == "static_upload" and int(r["bytes_uploaded_per_frame"]) != 0:
            sys.exit(f"skip.csv: a static scene uploaded {r['bytes_uploaded_per_frame']} bytes per frame")
        if r["case"] == "cull" and int(r["binds_per_frame"]) <= 0:
            sys.exit(f"skip.csv: no binds counted in {r}")
    print(f"facet-bench --skip output: {len(skip)} rows")


def check_renderer(out):
    renderer = rows(out / "renderer.csv", RENDERER_HEADER)
    for backend in ("opengl", "vulkan"):
        cases = {r["case"] for r in renderer if r["backend"] == backend}
        if cases != {"lattice", "lattice-nofrag"}:
            sys.exit(f"renderer.csv: {backend} has cases {sorted(cases)}, expected lattice and lattice-nofrag")
    for r in renderer:
        objects, draws = int(r["objects"]), int(r["draw_calls"])
        per_object = float(r["cpu_ms_median"]) * 1000 / objects
        if not 0 < draws <= objects or abs(per_object - float(r["renderer_us_per_object"])) > 0.01 * per_object:
            sys.exit(f"renderer.csv: inconsistent row {r}")
        if abs(float(r["renderer_us_per_object"]) / float(r["rhi_us_per_draw"]) - float(r["ratio"])) > 0.01:
            sys.exit(f"renderer.csv: the ratio of {r} is not renderer / rhi")
    return len(renderer)


def main():
    if sys.argv[1] == "--skip":
        return check_skip(pathlib.Path(sys.argv[2]))
    out = pathlib.Path(sys.argv[1])
    mapped = rows(out / "results.csv", RESULTS_HEADER)
    linear = rows(out / "results-linear.csv", RESULTS_HEADER)
    if not mapped or len(mapped) != len(linear):
        sys.exit(f"results.csv has {len(mapped)} rows, results-linear.csv {len(linear)}")
    overhead = rows(out / "overhead.csv", OVERHEAD_HEADER)
    for backend, variants in OVERHEAD_VARIANTS.items():
        got = {r["variant"] for r in overhead if r["backend"] == backend}
        if got != variants:
            sys.exit(f"overhead.csv: {backend} has raw baselines {sorted(got)}, expected {sorted(variants)}")
    for r in overhead:
        if float(r["raw_ms"]) <= 0 or abs(float(r["facet_ms"]) / float(r["raw_ms"]) - float(r["ratio"])) > 0.01:
            sys.exit(f"overhead.csv: inconsistent row {r}")
    for backend in ("opengl", "vulkan"):
        got = {r["variant"] for r in mapped if r["backend"] == backend and r["scene"] == "default+sky"}
        if got != LIT_VARIANTS:
            sys.exit(f"results.csv: default+sky on {backend} has {sorted(got)}, expected {sorted(LIT_VARIANTS)}")
    document = json.loads((out / "results.json").read_text())
    for r in document["results"]:
        if "tone_mapped" not in r or "linear" not in r:
            sys.exit("results.json: a row lacks its tone-mapped or linear errors")
        if "+" in r["scene"] and not r.get("prefilter_ms", 0) > 0:
            sys.exit(f"results.json: the lit row {r['scene']} {r['variant']} has no prefiltering time")
    if len(list((out / "images").glob("*.png"))) < len(mapped) + 1:
        sys.exit("images/ lacks an image per row plus the reference")
    renderer = check_renderer(out)
    print(f"facet-bench output: {len(mapped)} result rows, {len(overhead)} overhead rows, {renderer} renderer rows, "
          "and images")


if __name__ == "__main__":
    main()
