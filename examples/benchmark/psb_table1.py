#!/usr/bin/python3
# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Reproduces the paper's Table 1 (supervised labeling on the Princeton
segmentation benchmark) with `toposig features/train/label/evaluate`.

For each of the 19 categories of psb.tar.xz: train on the first 5 mesh ids
(sorted as numbers), test on the other 3; three pipelines: the classical
features alone (SB5 here), classical + signature (SB5+PDs here), and the
paper's kNN baseline (100 nearest training faces in signature space, no CRF).
Prints, per category, the accuracy (area-weighted) and Rand index error (%,
mean over the human segmentations of each test mesh, then over the 3 meshes)
beside the paper's columns, and the times.

The data are unpacked into the build folder (never into the sources):
  examples/benchmark/psb_table1.py --toposig build/src/toposig --work build/psb_bench
Options: --categories A,B (a subset), --jobs N (categories run in parallel),
--threads N (per toposig), --smoothness-grid L1,L2,... (passed to train),
--runs NAME (the subfolder of the results), --classifier xgboost (boosted trees instead of
the default random forest for the classical and signature pipelines), --segmentations (the CRF weight chosen against
the training shapes' human segmentations), --without-hks (no heat kernel signature among the
features of the XGBoost pipelines), --signature-radii LIST (passed to train for the signature
pipeline: global by default, or local signatures of geodesic balls; the kNN baseline keeps the
paper's global signature), --reuse (categories already run taken from their
result.txt) and --rerun knn (with --reuse: only these pipelines run again), --vertex-signatures DIR (NPY files DIR/<Cat>/<id>.npy
from `toposig signatures MESH --dim 21 --ecc --no-log`, imported instead of
recomputed), --markdown FILE (the table as markdown).
"""
import argparse
import concurrent.futures
import os
import subprocess
import sys
import time

PAPER = {  # SB5, SB5+PDs, SB6, SB19 (Rand index error, %), the paper's Table 1
    "Human": (21.3, 11.3, 14.3, 11.9), "Cup": (10.6, 10.1, 10.0, 9.9), "Glasses": (21.8, 25.0, 14.1, 13.7),
    "Airplane": (18.7, 9.3, 8.0, 7.9), "Ant": (9.7, 1.5, 2.3, 1.9), "Chair": (15.1, 7.3, 6.1, 5.4),
    "Octopus": (5.5, 3.4, 2.2, 1.8), "Table": (7.4, 2.5, 6.4, 6.2), "Teddy": (6.0, 3.5, 5.3, 3.1),
    "Hand": (21.1, 12.0, 13.9, 10.4), "Plier": (12.3, 9.2, 10.0, 5.4), "Fish": (20.9, 7.7, 14.2, 12.9),
    "Bird": (24.8, 13.5, 14.8, 10.4), "Armadillo": (18.4, 8.3, 8.4, 8.0), "Bust": (35.4, 22.0, 33.4, 21.4),
    "Mech": (22.7, 17.0, 12.7, 10.0), "Bearing": (25.0, 11.2, 21.7, 9.7), "Vase": (26.4, 17.8, 19.9, 16.0),
    "FourLeg": (25.6, 15.8, 14.7, 13.7),
}
PIPELINES = [("classical", ["--without-signature"]), ("signature", []), ("knn", ["--classifier", "knn"])]


def run(cmd, log=None):
    if log:
        log.write("$ " + " ".join(cmd) + "\n")
        log.flush()
    result = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if log:
        log.write(result.stdout)
    if result.returncode != 0:
        raise RuntimeError("failed (%d): %s\n%s" % (result.returncode, " ".join(cmd), result.stdout))
    return result.stdout


def read_categories(work):
    """{category: its mesh ids sorted as numbers}, from the unpacked benchmark in `work`."""
    categories = {}
    with open(os.path.join(work, "psb", "categories.tsv")) as f:
        next(f)
        for line in f:
            name, ids = line.split("\t")[:2]
            categories[name] = sorted(int(i) for i in ids.split(","))
    return categories


def segmentations_of(psb, i):
    """The human segmentations of mesh `i` of the category folder `psb`."""
    return sorted(os.path.join(psb, "seg", f) for f in os.listdir(os.path.join(psb, "seg"))
                  if f.startswith("%s_" % i) and f.endswith(".seg"))


def evaluate(toposig, psb, i, labels, log=None):
    """(accuracy, Rand index error) of the labels of mesh `i`, as fractions."""
    out = run([toposig, "evaluate", os.path.join(psb, "%s.off" % i), labels, "--truth",
               os.path.join(psb, "%s.lab" % i), "--seg"] + segmentations_of(psb, i), log)
    values = dict(line.split()[:2] for line in out.splitlines() if line.strip())
    return float(values["accuracy"]), float(values["rand_index_error"])


def category_run(args, category, ids):
    psb = os.path.join(args.work, "psb", category)
    out_dir = os.path.join(args.work, args.runs, category)
    done = os.path.join(out_dir, "result.txt")
    results = {}
    if args.reuse and os.path.exists(done):
        with open(done) as f:
            results = eval(f.read())
        if not args.rerun:
            return category, results
    loaded = bool(results)  # with --rerun: the pipelines not named are kept from result.txt
    os.makedirs(out_dir, exist_ok=True)
    cache = os.path.join(args.work, "cache")
    train, test = ids[:5], ids[5:]
    common = ["--cache", cache, "--threads", str(args.threads), "--quiet"]
    radii = ["--signature-radii", args.signature_radii] if args.signature_radii else []
    with open(os.path.join(out_dir, "log.txt"), "a" if loaded else "w") as log:
        # Features first (cached): the times below are then those of the classifier.
        t0 = time.time()
        for i in ids:
            mesh = os.path.join(psb, "%s.off" % i)
            cmd = [args.toposig, "features", mesh, "--signature-dim", str(args.signature_dim)] + radii + common
            if args.vertex_signatures:
                npy = os.path.join(args.vertex_signatures, category, "%s.npy" % i)
                if os.path.exists(npy):
                    cmd += ["--vertex-signatures", npy]
            run(cmd, log)
        feature_time = time.time() - t0
        for name, options in PIPELINES:
            if loaded and name not in args.rerun.split(","):
                continue
            model = os.path.join(out_dir, name + ".model")
            t0 = time.time()
            pairs = []
            for i in train:
                pairs += [os.path.join(psb, "%s.off" % i), os.path.join(psb, "%s.lab" % i)]
            grid = ["--smoothness-grid", args.smoothness_grid] if args.smoothness_grid and name != "knn" else []
            hks = ["--without-hks"] if args.without_hks and name != "knn" else []
            classifier = ["--classifier", args.classifier] if name != "knn" else []
            # train reads only the segmentations named after its training meshes.
            segs = ["--segmentations", os.path.join(psb, "seg")] if args.segmentations and name != "knn" else []
            # The classical pipeline has no signature: train refuses --signature-dim for it.
            dim = ["--signature-dim", str(args.signature_dim)] if name != "classical" else []
            run([args.toposig, "train", "--output", model] + dim
                + options + classifier + hks + grid + segs + (radii if name == "signature" else []) + common + pairs, log)
            train_time = time.time() - t0
            t0 = time.time()
            acc, rie = [], []
            for i in test:
                mesh = os.path.join(psb, "%s.off" % i)
                labels = os.path.join(out_dir, "%s.%s.lab" % (i, name))
                run([args.toposig, "label", model, mesh, "--output", labels] + common, log)
                a, r = evaluate(args.toposig, psb, i, labels, log)
                acc.append(a)
                rie.append(r)
            results[name] = (100 * sum(acc) / len(acc), 100 * sum(rie) / len(rie), train_time, time.time() - t0)
        results.setdefault("feature_time", feature_time)
        with open(os.path.join(out_dir, "result.txt"), "w") as f:
            f.write(repr(results) + "\n")
    return category, results


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--toposig", required=True)
    parser.add_argument("--work", required=True, help="a folder in the build tree")
    parser.add_argument("--data", required=True, help="psb.tar.xz, the Princeton Segmentation Benchmark")
    parser.add_argument("--categories", default="")
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--signature-dim", type=int, default=10)
    parser.add_argument("--vertex-signatures", default="")
    parser.add_argument("--markdown", default="")
    parser.add_argument("--smoothness-grid", default="", help="CRF weights tried by train (default: its own)")
    parser.add_argument("--segmentations", action="store_true", help="the CRF weight chosen against the human "
                        "segmentations of the training shapes (train --segmentations), not their label segments")
    parser.add_argument("--runs", default="runs", help="subfolder of --work for the models, labels and results")
    parser.add_argument("--classifier", default="forest", choices=["forest", "xgboost"],
                        help="train --classifier of the classical and signature pipelines: forest (default, "
                        "XGBoost's random forest) or xgboost (boosted trees; use another --runs folder)")
    parser.add_argument("--without-hks", action="store_true", help="no heat kernel signature among the features of "
                        "the XGBoost pipelines (use another --runs folder)")
    parser.add_argument("--signature-radii", default="", help="of the signature pipeline (toposig train "
                        "--signature-radii): global (default) and/or ball radii relative to the mean eccentricity "
                        "(use another --runs folder: --reuse does not check the radii)")
    parser.add_argument("--reuse", action="store_true", help="take the categories already run from their result.txt")
    parser.add_argument("--rerun", default="", help="with --reuse: these pipelines (classical,signature,knn) "
                        "run again, the others taken from result.txt")
    args = parser.parse_args()
    args.toposig = os.path.abspath(args.toposig)
    os.makedirs(args.work, exist_ok=True)
    if not os.path.exists(os.path.join(args.work, "psb", "categories.tsv")):
        subprocess.run(["tar", "xJf", args.data, "-C", args.work], check=True)
    categories = read_categories(args.work)
    chosen = args.categories.split(",") if args.categories else list(PAPER)
    for c in chosen:
        if c not in categories:
            sys.exit("unknown category " + c)
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for category, r in pool.map(lambda c: category_run(args, c, categories[c]), chosen):
            results[category] = r
            print("%s done: %s" % (category, r), file=sys.stderr, flush=True)

    head = ("| category | SB5 (paper) | SB5+PDs (paper) | SB6 (paper) | SB19 (paper) | classical RI | +signature RI "
            "| kNN RI | classical acc | +signature acc | kNN acc | features s | train s (cl/sig/knn) |")
    lines = [head, "|" + "---|" * 13]
    sums = [0.0] * 10
    better = 0
    for c in chosen:
        r = results[c]
        p = PAPER[c]
        cl, sg, kn = r["classical"], r["signature"], r["knn"]
        better += sg[1] < cl[1]
        row = list(p) + [cl[1], sg[1], kn[1], cl[0], sg[0], kn[0]]
        sums = [s + x for s, x in zip(sums, row)]
        lines.append("| %s | %s | %.1f | %.0f/%.0f/%.0f |" % (
            c, " | ".join("%.1f" % x for x in row), r["feature_time"], cl[2], sg[2], kn[2]))
    n = len(chosen)
    lines.append("| **mean** | %s | | |" % " | ".join("%.2f" % (s / n) for s in sums))
    table = "\n".join(lines)
    knn80 = sum(results[c]["knn"][0] >= 80 for c in chosen)
    summary = ("\nmean Rand index error with the signature: %.2f %% (paper SB5+PDs: 10.97)\n"
               "signature lowers the error in %d of %d categories\n"
               "kNN accuracy >= 80 %% in %d categories\n" % (sums[5] / n, better, n, knn80))
    print(table + summary)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(table + "\n" + summary)


if __name__ == "__main__":
    main()
