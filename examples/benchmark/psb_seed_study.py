#!/usr/bin/python3
# Copyright (c) 2026 The Topological_signatures_3 authors.
# SPDX-License-Identifier: LGPL-3.0-or-later
"""How much of Table 1's "signature against none" comparison is chance.

For each category of the Princeton benchmark (as psb_table1.py: train on the
first 5 mesh ids, test on the other 3), trains the classical and the
classical + signature classifiers with several seeds (the training faces drawn
and XGBoost's subsampling), on the feature matrices of `toposig features`, and
prints per category the Rand index error of each seed (most probable label of
each face, no CRF: the CRF moves the error by less than a point, see
segmentation.md), their mean, spread, accuracy, and the error of the averaged
probabilities of all the seeds.  Same classifier settings as `toposig train`
(multi:softprob, hist trees of depth 6, 60 rounds, eta 0.2, subsampling 0.7,
6000 faces per training mesh), through XGBoost's Python module (Debian
python3-xgboost, not a dependency of the package).

  examples/benchmark/psb_table1.py --toposig build/src/toposig --work build/psb_bench   # data, feature cache
  examples/benchmark/psb_seed_study.py --toposig build/src/toposig --work build/psb_bench --seeds 5 \\
      --markdown build/psb_bench/seed_study.md
"""
import argparse
import hashlib
import os
import subprocess

import numpy as np
import xgboost

from psb_table1 import PAPER, evaluate, read_categories


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--toposig", required=True)
    parser.add_argument("--work", required=True, help="psb_table1.py's --work (the data and the feature cache)")
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--categories", default="")
    parser.add_argument("--markdown", default="")
    args = parser.parse_args()
    out_dir = os.path.join(args.work, "seed_study")
    os.makedirs(out_dir, exist_ok=True)
    categories = read_categories(args.work)
    names = subprocess.run([args.toposig, "features", "--names"], stdout=subprocess.PIPE, text=True,
                           check=True).stdout.split()
    classical = [i for i, n in enumerate(names) if not n.startswith("sig_")]
    pipelines = [("classical", classical), ("signature", list(range(len(names))))]

    # The matrices kept here are named after the feature list, so that a change
    # of the features (new columns, other names) never reads stale ones.
    names_tag = hashlib.sha1(",".join(names).encode()).hexdigest()[:8]

    def features(category, i):
        npy = os.path.join(out_dir, "%s_%d-%s.npy" % (category, i, names_tag))
        if not os.path.exists(npy):
            subprocess.run([args.toposig, "features", os.path.join(args.work, "psb", category, "%d.off" % i),
                            "--cache", os.path.join(args.work, "cache"), "--quiet", "-o", npy], check=True)
        return np.load(npy)

    def scored(category, i, labels, tag):
        lab = os.path.join(out_dir, "%s_%d_%s.lab" % (category, i, tag))
        np.savetxt(lab, labels, fmt="%d")
        accuracy, error = evaluate(args.toposig, os.path.join(args.work, "psb", category), i, lab)
        return 100 * accuracy, 100 * error

    lines = ["| category | classical RI: mean (min-max) | +signature RI: mean (min-max) | difference | classical acc "
             "| +signature acc | averaged model RI (cl / sig) |", "|" + "---|" * 7]
    chosen = args.categories.split(",") if args.categories else list(PAPER)
    sums, lower = np.zeros(7), 0
    for category in chosen:
        ids = categories[category]
        train, test = ids[:5], ids[5:]
        x = {i: features(category, i) for i in ids}
        y = {i: np.loadtxt(os.path.join(args.work, "psb", category, "%d.lab" % i), dtype=int) for i in ids}
        label_count = int(max(y[i].max() for i in train) + 1)
        row = {}
        for name, columns in pipelines:
            averaged = {i: 0. for i in test}
            runs = []
            for seed in range(args.seeds):
                rng = np.random.default_rng(seed)
                sample = {i: np.sort(rng.choice(len(y[i]), min(6000, len(y[i])), replace=False)) for i in train}
                rows = np.vstack([x[i][sample[i]][:, columns] for i in train])
                labels = np.concatenate([y[i][sample[i]] for i in train])
                parameters = dict(objective="multi:softprob", num_class=label_count, tree_method="hist", max_depth=6,
                                  eta=0.2, subsample=0.7, colsample_bytree=0.7, nthread=2, seed=seed, verbosity=0)
                model = xgboost.train(parameters, xgboost.DMatrix(rows, label=labels), 60)
                score = np.zeros(2)
                for i in test:
                    p = model.predict(xgboost.DMatrix(x[i][:, columns]))
                    averaged[i] = averaged[i] + p / args.seeds
                    score += np.array(scored(category, i, p.argmax(1), "%s_%d" % (name, seed))) / len(test)
                runs.append(score)
            score = np.zeros(2)
            for i in test:
                score += np.array(scored(category, i, averaged[i].argmax(1), name + "_averaged")) / len(test)
            runs = np.array(runs)
            row[name] = (runs[:, 1].mean(), runs[:, 1].min(), runs[:, 1].max(), runs[:, 0].mean(), score[1])
        cl, sg = row["classical"], row["signature"]
        lower += sg[0] < cl[0]
        values = [cl[0], sg[0], sg[0] - cl[0], cl[3], sg[3], cl[4], sg[4]]
        sums += values
        lines.append("| %s | %.2f (%.1f-%.1f) | %.2f (%.1f-%.1f) | %+.2f | %.1f | %.1f | %.2f / %.2f |" % (
            category, cl[0], cl[1], cl[2], sg[0], sg[1], sg[2], sg[0] - cl[0], cl[3], sg[3], cl[4], sg[4]))
        print(lines[-1], flush=True)
    m = sums / len(chosen)
    lines.append("| **mean** | %.2f | %.2f | %+.2f | %.2f | %.2f | %.2f / %.2f |" % tuple(m))
    summary = "\nseed-mean error lower with the signature in %d of %d categories\n" % (lower, len(chosen))
    print("\n".join(lines) + summary)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write("\n".join(lines) + "\n" + summary)


if __name__ == "__main__":
    main()
