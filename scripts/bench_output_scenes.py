#!/usr/bin/env python3
"""Scenes and summary of scripts/bench-output.sh.

  bench_output_scenes.py FLIGHT.toml DIR     writes the benchmark's scene variants into DIR
  bench_output_scenes.py --summary RUNS DIR  prints the CSV (medians over the runs)
"""
import csv
import os
import re
import statistics
import sys

OUTPUTS = {  # case suffix: [output] keys (besides images)
    "nothing": "",
    "render_thread": "writer_threads = 0\n",
    "writer": "writer_threads = 1\n",
    "writer_lean": 'writer_threads = 1\nexr_compression = "none"\npng = false\n',
    # The land cover filtered trilinearly (land_cover.anisotropy = 1), nothing written or lean.
    "trilinear_nothing": "\n[land_cover]\nanisotropy = 1\n",
    "trilinear_lean": 'writer_threads = 1\nexr_compression = "none"\npng = false\n\n[land_cover]\nanisotropy = 1\n',
}
COMPRESSIONS = ["none", "rle", "zips", "zip", "piz"]
PNG_LEVELS = [0, 1, 3, 6, 9]  # output.png_compression, previews alone on the render thread


def write_scenes(flight_path, out_dir):
    text = open(flight_path).read()
    base = os.path.dirname(os.path.abspath(flight_path))
    text = re.sub(r'"(\.\./[^"]+)"', lambda m: '"%s"' % os.path.normpath(os.path.join(base, m.group(1))), text)
    head, output = text.split("[output]\n")
    ladar = head[: head.index('[[sensor]]\nname = "camera"')]
    ladar = ladar.replace("rate_hz = 5.0", "rate_hz = 30.0").replace("subsamples = 2", "subsamples = 1")
    scenes = {}
    for suffix, keys in OUTPUTS.items():
        scenes["flight_" + suffix] = head + "[output]\n" + output + keys
        for size in (128, 256):
            sized = ladar.replace("width_px = 128\nheight_px = 128", "width_px = %d\nheight_px = %d" % (size, size))
            scenes["ladar%d_%s" % (size, suffix)] = sized + '[output]\nimages = ["range"]\n' + keys
    sized = ladar.replace("width_px = 128\nheight_px = 128", "width_px = 256\nheight_px = 256")
    for suffix in ("render_thread", "writer"):
        scenes["ladar256_las_" + suffix] = sized + '[output]\nimages = ["range"]\npoints = ["las"]\n' + OUTPUTS[suffix]
    for c in COMPRESSIONS:
        scenes["ladar256_exr_%s" % c] = sized + '[output]\nimages = ["range"]\npng = false\nwriter_threads = 0\nexr_compression = "%s"\n' % c
    for level in PNG_LEVELS:
        keys = "exr = false\npng = true\nwriter_threads = 0\npng_compression = %d\n" % level
        scenes["flight_png_%d" % level] = head + "[output]\n" + output + keys
    for name, scene in scenes.items():
        with open(os.path.join(out_dir, name + ".toml"), "w") as f:
            f.write(scene)


def summary(runs_path, work):
    rows = {}
    for case, run, line, exr_bytes, png_bytes in csv.reader(open(runs_path)):
        m = re.search(r"(\d+) frames in ([\d.]+) s: ([\d.]+) frames/s", line)
        rows.setdefault(case, []).append((int(m.group(1)), float(m.group(2)), float(m.group(3)), int(exr_bytes),
                                          int(png_bytes)))
    print("case,frames,runs,fps_median,fps_min,fps_max,exr_bytes_per_frame,write_ms_median,png_bytes_per_frame")
    for case in sorted(rows):
        r = rows[case]
        fps = [x[2] for x in r]
        frames = r[0][0]
        write_ms = []
        timings = os.path.join(work, "timings_%s.csv" % case)
        if os.path.exists(timings):
            write_ms = [float(t["write_ms"]) for t in csv.DictReader(open(timings)) if int(t["frame"]) > 0]
        print("%s,%d,%d,%.2f,%.2f,%.2f,%d,%.2f,%d" % (case, frames, len(r), statistics.median(fps), min(fps),
                                                     max(fps), r[0][3] // frames,
                                                     statistics.median(write_ms) if write_ms else 0.0,
                                                     r[0][4] // frames))


if __name__ == "__main__":
    if sys.argv[1] == "--summary":
        summary(sys.argv[2], sys.argv[3])
    else:
        write_scenes(sys.argv[1], sys.argv[2])
