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
(its default random forest: multi:softprob, one round of 100 hist trees of
depth 12 per label, 63 % of the rows per tree, sqrt of the columns per split,
learning rate 1, L2 weight 1e-5, 6000 faces per training mesh; with
--classifier xgboost those of `train --classifier xgboost`: boosted trees of
depth 6, 60 rounds, eta 0.2, subsampling 0.7), through XGBoost's Python module
(Debian python3-xgboost, not a dependency of the package).

  examples/benchmark/psb_table1.py --toposig build/src/toposig --work build/psb_bench   # data, feature cache
  examples/benchmark/psb_seed_study.py --toposig build/src/toposig --work build/psb_bench --seeds 5 \\
      --markdown build/psb_bench/seed_study.md

With --without-hks the heat kernel signature's columns are left out of both
pipelines (the paper's kind of classical features, psb_table1.py --without-hks).

With --local-radii r1,r2,... the second pipeline is the classical features plus
*local* signatures instead of the global one: for each radius R = r * (the
mean eccentricity of the mesh), the vector of the diagram of min(f_x, R), the
signature of the geodesic ball of radius R around x (points whose saddle value
is below R, their peak value clipped to R; the 10 largest pair terms, SPEC
section 4, without the eccentricity term), averaged over the 3 vertices of each
face and replaced by its area quantile on the mesh, as `toposig features` does
with the global signature.  The diagrams come from `toposig diagrams`, kept in
WORK/seed_study/diagrams.  The library computes these vectors too
(`ball_radius(R)`, `toposig signatures --ball-radius R`), and `toposig
features --signature-radii` these per-face columns (its table with the CRF:
segmentation.md); here they are recomputed independently from the diagrams.
"""
import argparse
import hashlib
import os
import subprocess

import numpy as np
import xgboost

from psb_table1 import PAPER, evaluate, read_categories


def read_off(path):
    """(vertices, triangles) of an OFF file of triangles, as the benchmark's."""
    tokens = open(path).read().split()
    n, m = int(tokens[1]), int(tokens[2])
    vertices = np.array(tokens[4:4 + 3 * n], float).reshape(n, 3)
    faces = np.array(tokens[4 + 3 * n:4 + 3 * n + 4 * m], int).reshape(m, 4)
    if (faces[:, 0] != 3).any():
        raise SystemExit(path + ": not a triangle mesh")
    return vertices, faces[:, 1:]


def area_quantiles(values, area):
    """Each column replaced by the fraction of the area where it is smaller, plus half where equal."""
    out = np.empty_like(values)
    for c in range(values.shape[1]):
        unique, inverse = np.unique(values[:, c], return_inverse=True)
        a = np.bincount(inverse, weights=area, minlength=len(unique))
        out[:, c] = (np.cumsum(a) - 0.5 * a)[inverse] / area.sum()
    return out


def ball_signatures(birth, death, radius, terms=10):
    """The `terms` largest pair terms of the diagrams of min(f_x, radius), one row per vertex.

    `birth`, `death`: the finite points of each vertex's diagram, padded with (0, 0).
    The essential point contributes the distances to the diagonal; the largest
    terms only involve the `terms` points farthest from the diagonal (a pair's
    term is at most the smaller of their distances), so only those are kept."""
    kept = birth < radius
    death = np.where(kept, np.minimum(death, radius), 0.)
    birth = np.where(kept, birth, 0.)
    to_diagonal = (death - birth) / 2
    order = np.argsort(-to_diagonal, 1)[:, :terms]
    birth, death, to_diagonal = (np.take_along_axis(a, order, 1) for a in (birth, death, to_diagonal))
    far = np.maximum(np.abs(birth[:, :, None] - birth[:, None, :]), np.abs(death[:, :, None] - death[:, None, :]))
    pair = np.minimum(far, np.minimum(to_diagonal[:, :, None], to_diagonal[:, None, :]))
    upper = np.triu_indices(birth.shape[1], 1)
    values = np.concatenate([pair[:, upper[0], upper[1]], to_diagonal], 1)
    values = -np.sort(-values, 1)[:, :terms]
    return np.pad(values, ((0, 0), (0, terms - values.shape[1])))


def face_local_signatures(mesh, diagrams, radii):
    """Per-face area quantiles of the local signatures (rows `vertex birth death` of `toposig diagrams`)."""
    vertices, faces = mesh
    n = len(vertices)
    vertex = diagrams[:, 0].astype(int)
    essential = np.isinf(diagrams[:, 2])
    eccentricity = np.zeros(n)
    eccentricity[vertex[essential]] = diagrams[essential, 1]
    finite = diagrams[~essential][np.argsort(vertex[~essential], kind="stable")]
    owner = finite[:, 0].astype(int)
    count = np.bincount(owner, minlength=n)
    slot = np.arange(len(owner)) - (np.cumsum(count) - count)[owner]
    scale = eccentricity.mean()
    birth, death = np.zeros((n, max(1, count.max()))), np.zeros((n, max(1, count.max())))
    birth[owner, slot], death[owner, slot] = finite[:, 1] / scale, finite[:, 2] / scale
    columns = []
    for r in radii:
        per_vertex = np.vstack([ball_signatures(birth[s:s + 4000], death[s:s + 4000], r) for s in range(0, n, 4000)])
        columns.append(per_vertex[faces].mean(1))
    edges = vertices[faces[:, 1:]] - vertices[faces[:, :1]]
    area = 0.5 * np.linalg.norm(np.cross(edges[:, 0], edges[:, 1]), axis=1)
    return area_quantiles(np.hstack(columns), area)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--toposig", required=True)
    parser.add_argument("--work", required=True, help="psb_table1.py's --work (the data and the feature cache)")
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--categories", default="")
    parser.add_argument("--markdown", default="")
    parser.add_argument("--local-radii", default="",
                        help="r1,r2,...: the second pipeline takes local signatures of these radii "
                             "(fractions of the mean eccentricity) instead of the global one")
    parser.add_argument("--classifier", default="forest", choices=["forest", "xgboost"],
                        help="the settings of train --classifier forest (default, XGBoost's random forest) "
                             "or xgboost (boosted trees)")
    parser.add_argument("--without-hks", action="store_true",
                        help="leave the heat kernel signature out of both pipelines (psb_table1.py --without-hks)")
    parser.add_argument("--threads", type=int, default=2, help="of toposig diagrams")
    args = parser.parse_args()
    local_radii = [float(r) for r in args.local_radii.split(",")] if args.local_radii else []
    out_dir = os.path.join(args.work, "seed_study")
    os.makedirs(out_dir, exist_ok=True)
    categories = read_categories(args.work)
    names = subprocess.run([args.toposig, "features", "--names"], stdout=subprocess.PIPE, text=True,
                           check=True).stdout.split()
    classical = [i for i, n in enumerate(names)
                 if not n.startswith("sig_") and not (args.without_hks and n.startswith("hks_"))]
    second = classical + list(range(len(names), len(names) + 10 * len(local_radii))) if local_radii else \
        classical + [i for i, n in enumerate(names) if n.startswith("sig_")]
    pipelines = [("classical", classical), ("local" if local_radii else "signature", second)]

    # The matrices kept here are named after the feature list, so that a change
    # of the features (new columns, other names) never reads stale ones.
    names_tag = hashlib.sha1(",".join(names).encode()).hexdigest()[:8]

    def features(category, i):
        npy = os.path.join(out_dir, "%s_%d-%s.npy" % (category, i, names_tag))
        if not os.path.exists(npy):
            subprocess.run([args.toposig, "features", os.path.join(args.work, "psb", category, "%d.off" % i),
                            "--cache", os.path.join(args.work, "cache"), "--quiet", "-o", npy], check=True)
        return np.load(npy)

    def local_signatures(category, i):
        mesh = os.path.join(args.work, "psb", category, "%d.off" % i)
        text = os.path.join(out_dir, "diagrams", "%s_%d.txt" % (category, i))
        if not os.path.exists(text):
            os.makedirs(os.path.dirname(text), exist_ok=True)
            subprocess.run([args.toposig, "diagrams", mesh, "--threads", str(args.threads), "--quiet", "-o",
                            text + ".part"], check=True)
            os.replace(text + ".part", text)
        return face_local_signatures(read_off(mesh), np.loadtxt(text, ndmin=2), local_radii)

    def scored(category, i, labels, tag):
        lab = os.path.join(out_dir, "%s_%d_%s.lab" % (category, i, tag))
        np.savetxt(lab, labels, fmt="%d")
        accuracy, error = evaluate(args.toposig, os.path.join(args.work, "psb", category), i, lab)
        return 100 * accuracy, 100 * error

    added = "+local signature" if local_radii else "+signature"
    lines = ["| category | classical RI: mean (min-max) | %s RI: mean (min-max) | difference | classical acc "
             "| %s acc | averaged model RI (cl / sig) |" % (added, added), "|" + "---|" * 7]
    chosen = args.categories.split(",") if args.categories else list(PAPER)
    sums, lower = np.zeros(7), 0
    for category in chosen:
        ids = categories[category]
        train, test = ids[:5], ids[5:]
        x = {i: features(category, i) for i in ids}
        if local_radii:  # the second pipeline's columns: the classical ones, then the local signatures
            x = {i: np.hstack([x[i], local_signatures(category, i)]) for i in ids}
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
                rounds = 60
                if args.classifier == "forest":  # train --classifier forest's settings
                    parameters.update(max_depth=12, eta=1, subsample=0.63, num_parallel_tree=100, reg_lambda=1e-5,
                                      colsample_bynode=np.sqrt(len(columns)) / len(columns))
                    del parameters["colsample_bytree"]
                    rounds = 1
                model = xgboost.train(parameters, xgboost.DMatrix(rows, label=labels), rounds)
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
        cl, sg = row["classical"], row[pipelines[1][0]]
        lower += sg[0] < cl[0]
        values = [cl[0], sg[0], sg[0] - cl[0], cl[3], sg[3], cl[4], sg[4]]
        sums += values
        lines.append("| %s | %.2f (%.1f-%.1f) | %.2f (%.1f-%.1f) | %+.2f | %.1f | %.1f | %.2f / %.2f |" % (
            category, cl[0], cl[1], cl[2], sg[0], sg[1], sg[2], sg[0] - cl[0], cl[3], sg[3], cl[4], sg[4]))
        print(lines[-1], flush=True)
    m = sums / len(chosen)
    lines.append("| **mean** | %.2f | %.2f | %+.2f | %.2f | %.2f | %.2f / %.2f |" % tuple(m))
    summary = "\nseed-mean error lower with the %s in %d of %d categories\n" % (
        "local signatures" if local_radii else "signature", lower, len(chosen))
    print("\n".join(lines) + summary)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write("\n".join(lines) + "\n" + summary)


if __name__ == "__main__":
    main()
