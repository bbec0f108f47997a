#!/usr/bin/python3
# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Shape matching on the TOSCA pairs (the paper's Figure 10), through toposig.

For each pair of pairs.tsv: `toposig match --single` with and without the
signature (the map before refinement and after ZoomOut), and `toposig match`
as shipped (its candidate maps and the one it chooses by their quality without
ground truth); `toposig evaluate-map` on all the maps; then per class the mean
error, the fractions within 0.05 and 0.1, strict and symmetry-aware, the
timings, and the averaged cumulative curves as SVG; for the chosen maps, the
share within 0.05, the worst pair, how often the choice is the best candidate,
and the ROC of each quality measure as a detector of failed maps.  TOSCA is
read from its folder and never copied into the repository; all outputs go to
OUT (in the build folder).

The probe functions are weighted as in the paper (learned descriptor weights),
held out by class: for each class, `toposig learn-weights` on all the pairs of
pairs.tsv of the other seven classes (with and without the signature), then
the class's pairs matched with those weights (`match --probe-weights`).  With
--unit-weights, every probe function has weight 1 (`match` without weights).

usage: matching_benchmark.py TOPOSIG OUT --data DIR [--classes a,b] [--limit N]
                             [--match-args "..."] [--timing-pair A B]
                             [--unit-weights] [--regularization R]
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys
import time

parser = argparse.ArgumentParser()
parser.add_argument("toposig")
parser.add_argument("out")
parser.add_argument("--data", required=True, help="the TOSCA folder: NAME.off and corres/NAME.vts")
parser.add_argument("--classes", default="")
parser.add_argument("--limit", type=int, default=0, help="at most N pairs per class (0: all)")
parser.add_argument("--match-args", default="", help="more options for toposig match")
parser.add_argument("--timing-pair", nargs=2, default=["cat0", "cat2"],
                    help="a pair matched once more without the cache, for the timing")
parser.add_argument("--unit-weights", action="store_true",
                    help="no learned probe weights (default: learned per class on the pairs of the other classes)")
parser.add_argument("--regularization", default="0.02", help="learn-weights --regularization")
args = parser.parse_args()

os.makedirs(args.out, exist_ok=True)
maps_dir = os.path.join(args.out, "maps")
cache_dir = os.path.join(args.out, "cache")
os.makedirs(maps_dir, exist_ok=True)
os.makedirs(cache_dir, exist_ok=True)
extra = args.match_args.split()
# The options of --match-args that learn-weights takes too (they change the probes or the shapes).
learn_extra = []
for i, word in enumerate(extra):
    if word in ("--basis-size", "--fmap-size", "--alpha", "--signature-dim") and i + 1 < len(extra):
        learn_extra += [word, extra[i + 1]]


def mesh(name):
    return os.path.join(args.data, name + ".off")


def vts(name, sym=False):
    return os.path.join(args.data, "corres", name + (".sym.vts" if sym else ".vts"))


def run(command):
    start = time.monotonic()
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit("failed: " + " ".join(command) + "\n" + done.stderr)
    return done.stdout, time.monotonic() - start


def class_of(name):
    return re.sub(r"\d+$", "", name)


pairs = []
with open(os.path.join(args.data, "pairs.tsv")) as f:
    for line in f:
        if line.strip():
            a, b = line.split()
            pairs.append((a, b))
classes = sorted({class_of(a) for a, _ in pairs})
if args.classes:
    classes = [c for c in classes if c in args.classes.split(",")]
chosen = []
for c in classes:
    in_class = [p for p in pairs if class_of(p[0]) == c]
    chosen += in_class[: args.limit] if args.limit else in_class

VARIANTS = [("with", ["--single"]), ("without", ["--single", "--without-signature"])]
# A map fails when its mean symmetry-aware error is above this (the ROC's positives).
FAILURE = 0.04
# A choice counts as the best candidate when its error is within this of the least.
PICK_TOLERANCE = 0.001
QUALITIES = ["distortion", "coverage", "orthogonality", "commutativity"]
SIGNATURE_OPTIONS = ("--signature-dim", "--signature-weight")  # refused with --without-signature


def without_signature_options(words):
    """`words` without the signature's options and their values."""
    kept, skip = [], False
    for i, word in enumerate(words):
        if skip:
            skip = False
        elif word in SIGNATURE_OPTIONS:
            skip = True
        elif not word.startswith(tuple(o + "=" for o in SIGNATURE_OPTIONS)):
            kept.append(word)
    return kept


def variant_args(words, flags):
    return without_signature_options(words) if "--without-signature" in flags else words


# Held out by class: the weights used on class c are learned on the other classes' pairs.
def weights_flags(c, variant, flags):
    if args.unit_weights:
        return []
    path = os.path.join(args.out, "weights", "%s_%s.txt" % (c, variant))
    if not os.path.exists(path):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        training = []
        for a, b in pairs:
            if class_of(a) != c:
                training += [mesh(a), mesh(b), vts(a), vts(b)]
        out, seconds = run([args.toposig, "learn-weights", "--output", path, "--cache", cache_dir,
                            "--regularization", args.regularization] + [f for f in flags if f != "--single"] +
                           variant_args(learn_extra, flags) +
                           training)
        print("weights for %s, %s the signature: %s" % (c, variant, out.strip().splitlines()[-1]), flush=True)
    return ["--probe-weights", path]


STAGES = ["initial", "refined"]
line_re = re.compile(r"map (\S+): mean (\S+) symmetry-aware (\S+); within 0.05: (\S+) symmetry-aware (\S+); "
                     r"within 0.1: (\S+) symmetry-aware (\S+)")


def match_candidates(a, b):
    """`toposig match` as shipped: its candidates (quality and true errors), the one it chose and its map
    (the chosen candidate's, or that map refined on with --candidate-basis-size)."""
    stem = os.path.join(maps_dir, "%s_%s_chosen" % (a, b))
    flags = weights_flags(class_of(a), "with", [])
    out, seconds = run([args.toposig, "match", mesh(a), mesh(b), "--output", stem + ".txt", "--cache", cache_dir,
                        "--candidates", stem + ".csv", "--candidate-maps", stem + ".cand"] + extra + flags)
    m = re.search(r"functional map and refinement in (\S+) s", out)
    with open(stem + ".csv") as f:
        candidates = list(csv.DictReader(f))
    files = [stem + ".cand%d.txt" % i for i in range(len(candidates))] + [stem + ".txt"]
    out, _ = run([args.toposig, "evaluate-map", mesh(a), mesh(b)] + files +
                 ["--truth", vts(a), vts(b), "--sym", vts(b, True)])
    numbers = [line_re.search(l) for l in out.splitlines() if l.startswith("map ")]

    def errors(n):
        return {"mean": float(n.group(2)), "mean_sym": float(n.group(3)),
                "within005": float(n.group(4)), "within005_sym": float(n.group(5))}
    rows = [dict(name=c["name"], chosen=c["chosen"] == "1", quality={q: float(c[q]) for q in QUALITIES}, **errors(n))
            for c, n in zip(candidates, numbers)]
    return {"candidates": rows, "final": errors(numbers[-1]), "matching": float(m.group(1)) if m else None,
            "wall": seconds}
results = []
for a, b in chosen:
    files, timings = [], {}
    for variant, flags in VARIANTS:
        stem = os.path.join(maps_dir, "%s_%s_%s" % (a, b, variant))
        out, seconds = run([args.toposig, "match", mesh(a), mesh(b), "--output", stem + ".refined.txt",
                            "--initial-output", stem + ".initial.txt", "--cache", cache_dir] + flags +
                           variant_args(extra, flags) +
                           weights_flags(class_of(a), variant, flags))
        m = re.search(r"functional map and refinement in (\S+) s", out)
        timings[variant] = {"wall": seconds, "matching": float(m.group(1)) if m else None}
        files += [stem + ".initial.txt", stem + ".refined.txt"]
    curve_file = os.path.join(maps_dir, "%s_%s.curve.csv" % (a, b))
    out, _ = run([args.toposig, "evaluate-map", mesh(a), mesh(b)] + files +
                 ["--truth", vts(a), vts(b), "--sym", vts(b, True), "--curve", curve_file])
    numbers = [line_re.search(l) for l in out.splitlines() if l.startswith("map ")]
    record = {"pair": [a, b], "class": class_of(a), "timings": timings, "errors": {}}
    with open(curve_file) as f:
        rows = list(csv.reader(f))
    radii = [float(r[0]) for r in rows[1:]]
    for index, (variant, _) in enumerate(VARIANTS):
        for s_index, stage in enumerate(STAGES):
            m = numbers[2 * index + s_index]
            column = 2 * (2 * index + s_index)
            record["errors"]["%s/%s" % (variant, stage)] = {
                "mean": float(m.group(2)), "mean_sym": float(m.group(3)),
                "within005": float(m.group(4)), "within005_sym": float(m.group(5)),
                "within01": float(m.group(6)), "within01_sym": float(m.group(7)),
                "curve": [float(r[1 + column]) for r in rows[1:]],
                "curve_sym": [float(r[2 + column]) for r in rows[1:]]}
    record["choice"] = match_candidates(a, b)
    results.append(record)
    e = record["errors"]
    kept = record["choice"]["final"]
    print("%-10s %-10s sym mean: with %.4f -> %.4f, without %.4f -> %.4f; sym <= 0.05 with refined %.3f, chosen %.3f"
          % (a, b, e["with/initial"]["mean_sym"], e["with/refined"]["mean_sym"], e["without/initial"]["mean_sym"],
             e["without/refined"]["mean_sym"], e["with/refined"]["within005_sym"], kept["within005_sym"]), flush=True)

# The timing of one pair end to end, from the mesh files to the map written,
# signature included, without the cache.
ta, tb = args.timing_pair
_, cold = run([args.toposig, "match", mesh(ta), mesh(tb), "--output", os.path.join(args.out, "timing_map.txt")] + extra +
              weights_flags(class_of(ta), "with", []))


def average(values):
    return sum(values) / len(values) if values else float("nan")


keys = ["%s/%s" % (v, s) for v, _ in VARIANTS for s in STAGES]
table = ["| class | pairs | signature | stage | mean error | sym. mean error | <= 0.05 | sym. <= 0.05 | <= 0.1 | "
         "sym. <= 0.1 | match time (s) |", "|---|---|---|---|---|---|---|---|---|---|---|"]
summary = {"classes": {}, "timing_pair": [ta, tb], "timing_pair_seconds": cold,
           "learned_weights": not args.unit_weights, "regularization": args.regularization}
improved = 0
for c in classes + ["all"]:
    rs = [r for r in results if c == "all" or r["class"] == c]
    if not rs:
        continue
    summary["classes"][c] = {}
    for key in keys:
        variant, stage = key.split("/")
        agg = {f: average([r["errors"][key][f] for r in rs])
               for f in ["mean", "mean_sym", "within005", "within005_sym", "within01", "within01_sym"]}
        agg["curve"] = [average(x) for x in zip(*[r["errors"][key]["curve"] for r in rs])]
        agg["curve_sym"] = [average(x) for x in zip(*[r["errors"][key]["curve_sym"] for r in rs])]
        summary["classes"][c][key] = agg
        t = average([r["timings"][variant]["matching"] for r in rs])
        table.append("| %s | %d | %s | %s | %.4f | %.4f | %.3f | %.3f | %.3f | %.3f | %.2f |" % (
            c, len(rs), variant, "before refinement" if stage == "initial" else "ZoomOut", agg["mean"],
            agg["mean_sym"], agg["within005"], agg["within005_sym"], agg["within01"], agg["within01_sym"], t))
    if c != "all" and summary["classes"][c]["with/initial"]["mean_sym"] < summary["classes"][c]["without/initial"]["mean_sym"]:
        improved += 1
summary["classes_improved_before_refinement"] = improved
summary["number_of_classes"] = len(classes)
summary["refined_with_signature_sym_within005_over_pairs"] = summary["classes"]["all"]["with/refined"]["within005_sym"]


# The choice among the candidates, and each quality measure as a detector of failed maps.
def roc(scores, failed):
    """(false positive rate, true positive rate, threshold) from the strictest threshold, and the area under it."""
    points, positives, negatives = [(0.0, 0.0, float("inf"))], sum(failed), len(failed) - sum(failed)
    order = sorted(range(len(scores)), key=lambda i: -scores[i])
    tp = fp = 0
    for rank, i in enumerate(order):
        tp += failed[i]
        fp += not failed[i]
        if rank + 1 == len(order) or scores[order[rank + 1]] != scores[i]:
            points.append((fp / max(negatives, 1), tp / max(positives, 1), scores[i]))
    area = sum((x1 - x0) * (y0 + y1) / 2 for (x0, y0, _), (x1, y1, _) in zip(points, points[1:]))
    return points, area


chosen_rows = [[c for c in r["choice"]["candidates"] if c["chosen"]][0] for r in results]
picked_best = sum(c["mean_sym"] <= min(x["mean_sym"] for x in r["choice"]["candidates"]) + PICK_TOLERANCE
                  for c, r in zip(chosen_rows, results))
final_rows = [r["choice"]["final"] for r in results]
worst = max(range(len(results)), key=lambda i: final_rows[i]["mean_sym"])
choice = {"within005_sym": average([c["within005_sym"] for c in final_rows]),
          "within005": average([c["within005"] for c in final_rows]),
          "best_candidate_within005_sym": average([max(x["within005_sym"] for x in r["choice"]["candidates"])
                                                   for r in results]),
          "worst_pair": results[worst]["pair"], "worst_mean_sym": final_rows[worst]["mean_sym"],
          "picked_best": picked_best / len(results), "pick_tolerance": PICK_TOLERANCE,
          "candidates_per_pair": average([len(r["choice"]["candidates"]) for r in results]),
          "matching_seconds": average([r["choice"]["matching"] for r in results]),
          "single_matching_seconds": average([r["timings"]["with"]["matching"] for r in results]),
          "failure": FAILURE, "roc": {}}
every = [c for r in results for c in r["choice"]["candidates"]]
failed = [c["mean_sym"] > FAILURE for c in every]
with open(os.path.join(args.out, "roc.csv"), "w") as f:
    f.write("measure,false_positive_rate,true_positive_rate,threshold\n")
    for q in QUALITIES:
        # Larger means worse for every measure but coverage.
        scores = [-c["quality"][q] if q == "coverage" else c["quality"][q] for c in every]
        points, area = roc(scores, failed)
        best = max(points, key=lambda p: p[1] - p[0])
        choice["roc"][q] = {"auc": area, "youden_threshold": -best[2] if q == "coverage" else best[2],
                            "true_positive_rate": best[1], "false_positive_rate": best[0]}
        for x, y, t in points:
            f.write("%s,%.6f,%.6f,%.17g\n" % (q, x, y, -t if q == "coverage" else t))
summary["choice"] = choice


# The curves: one SVG per class, symmetry-aware (solid) and strict (dashed).
def svg_curves(path, title, curves):
    w, h, left, bottom, top, right = 360, 260, 48, 36, 28, 12
    pw, ph = w - left - right, h - top - bottom
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="11">'
           % (w, h), '<rect width="100%" height="100%" fill="white"/>',
           '<text x="%d" y="16" text-anchor="middle" font-size="13">%s</text>' % (w // 2, title)]
    for i in range(6):
        y = top + ph - ph * i / 5
        x = left + pw * i / 5
        out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (left, y, left + pw, y))
        out.append('<text x="%d" y="%.1f" text-anchor="end">%d</text>' % (left - 4, y + 4, 20 * i))
        out.append('<text x="%.1f" y="%d" text-anchor="middle">%.2f</text>' % (x, top + ph + 14, 0.05 * i))
    out.append('<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="black"/>' % (left, top, pw, ph))
    out.append('<text x="%d" y="%d" text-anchor="middle">geodesic error / sqrt(area)</text>' % (left + pw // 2, h - 4))
    out.append('<text x="12" y="%d" transform="rotate(-90 12 %d)" text-anchor="middle">%% of points</text>'
               % (top + ph // 2, top + ph // 2))
    for k, (label, colour, dash, ys) in enumerate(curves):
        pts = " ".join("%.1f,%.1f" % (left + pw * r / 0.25, top + ph - ph * y) for r, y in zip(radii, ys))
        out.append('<polyline points="%s" fill="none" stroke="%s" stroke-width="1.6"%s/>'
                   % (pts, colour, ' stroke-dasharray="4 3"' if dash else ""))
        out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" stroke-width="1.6"%s/>'
                   % (left + pw - 150, top + ph - 12 - 13 * k, left + pw - 130, top + ph - 12 - 13 * k, colour,
                      ' stroke-dasharray="4 3"' if dash else ""))
        out.append('<text x="%d" y="%d">%s</text>' % (left + pw - 126, top + ph - 8 - 13 * k, label))
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


for c in summary["classes"]:
    s = summary["classes"][c]
    svg_curves(os.path.join(args.out, "curves_%s.svg" % c), "%s (%d pairs), before refinement" % (
        c, len([r for r in results if c == "all" or r["class"] == c])), [
        ("with signature, sym.", "#d62728", False, s["with/initial"]["curve_sym"]),
        ("without, sym.", "#e6a800", False, s["without/initial"]["curve_sym"]),
        ("with signature, strict", "#d62728", True, s["with/initial"]["curve"]),
        ("without, strict", "#e6a800", True, s["without/initial"]["curve"])])
    svg_curves(os.path.join(args.out, "curves_%s_zoomout.svg" % c), "%s, after ZoomOut" % c, [
        ("with signature, sym.", "#d62728", False, s["with/refined"]["curve_sym"]),
        ("without, sym.", "#e6a800", False, s["without/refined"]["curve_sym"]),
        ("with signature, strict", "#d62728", True, s["with/refined"]["curve"]),
        ("without, strict", "#e6a800", True, s["without/refined"]["curve"])])

with open(os.path.join(args.out, "table.md"), "w") as f:
    f.write("\n".join(table) + "\n")
with open(os.path.join(args.out, "summary.json"), "w") as f:
    json.dump({"summary": summary, "pairs": results, "radii": radii}, f)
print("\n".join(table))
print("classes where the signature lowers the symmetry-aware mean error before refinement: %d of %d"
      % (improved, len(classes)))
print("after ZoomOut, with the signature, fraction of points with symmetry-aware error <= 0.05 (mean over pairs): %.4f"
      % summary["refined_with_signature_sym_within005_over_pairs"])
print("pair %s -> %s without cache, signature included, load to map written: %.2f s" % (ta, tb, cold))
print("chosen maps (%.1f candidates per pair): symmetry-aware <= 0.05 %.4f (best candidate of each pair %.4f); "
      "worst pair %s -> %s, mean symmetry-aware error %.4f; the best candidate (within %g) in %.3f of the pairs; "
      "matching %.2f s (one map %.2f s)" % (
          choice["candidates_per_pair"], choice["within005_sym"], choice["best_candidate_within005_sym"],
          choice["worst_pair"][0], choice["worst_pair"][1], choice["worst_mean_sym"], PICK_TOLERANCE,
          choice["picked_best"], choice["matching_seconds"], choice["single_matching_seconds"]))
for q in QUALITIES:
    r = choice["roc"][q]
    print("%s as a detector of maps with mean symmetry-aware error > %g (%d of %d candidate maps): AUC %.3f; "
          "best threshold %.4g (true positive rate %.3f, false positive rate %.3f)" % (
              q, FAILURE, sum(failed), len(failed), r["auc"], r["youden_threshold"], r["true_positive_rate"],
              r["false_positive_rate"]))
