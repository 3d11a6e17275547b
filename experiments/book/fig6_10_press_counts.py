#!/usr/bin/env python3
"""Book Fig. 6.10: sorts the PRESS actions a run recorded (experiment.record_actions,
<run>/actions.csv) into the book's categories and prints, per run, the mean count per
trial in each category after 250, 500, 750 and 1000 steps, with its 95% confidence
interval over the trials (Student t). Light World, the code's sensors (10 at the light):
the agent is on an object exactly when all four sensors of its colour read 10 (a sensor
measures along one axis only, so two opposite ones read 10 in the object's row or column).

Usage: fig6_10_press_counts.py <experiment folder> [--csv out.csv]
The optional CSV has run, category, step, mean, ci95 for every 25 steps (for plotting).
"""
import csv
import math
import os
import sys

CATEGORIES = ["key", "lock, holding the key, door locked", "lock, otherwise", "open door", "elsewhere"]
T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262,
        10: 2.228, 11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 15: 2.131, 16: 2.120, 17: 2.110,
        18: 2.101, 19: 2.093, 20: 2.086, 21: 2.080, 22: 2.074, 23: 2.069, 24: 2.064, 25: 2.060,
        26: 2.056, 27: 2.052, 28: 2.048, 29: 2.045, 30: 2.042}


def category(row):
    def on(colour):
        return all(float(row[colour + "-" + d]) == 10.0 for d in ("E", "W", "N", "S"))
    if on("RED"):
        return "key"
    if on("GREEN"):
        if float(row["KEY"]) == 1.0 and float(row["LOCKED"]) == 1.0:
            return "lock, holding the key, door locked"
        return "lock, otherwise"
    if on("BLUE"):
        return "open door"
    return "elsewhere"


def mean_ci(values):
    n = len(values)
    m = sum(values) / n
    if n < 2:
        return m, float("nan")
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1))
    return m, T975.get(n - 1, 1.96) * sd / math.sqrt(n)


def trials_of(run_dir):
    """Trial indices of the run's saved trials (the trial files), so that a trial that
    never pressed counts as 0."""
    names = os.listdir(os.path.join(run_dir, "trials"))
    return sorted(int(n[len("trial-"):-len(".csv")]) for n in names if n.startswith("trial-"))


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    root = argv[1]
    out_csv = argv[argv.index("--csv") + 1] if "--csv" in argv else None
    runs = sorted(d for d in os.listdir(root) if os.path.isfile(os.path.join(root, d, "actions.csv")))
    if not runs:
        sys.exit(root + ": no <run>/actions.csv here (run the experiment with experiment.record_actions)")
    curve_rows = []
    print("| run | category | trials | after 250 | after 500 | after 750 | after 1000 (95% CI) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for run in runs:
        trials = trials_of(os.path.join(root, run))
        steps = {t: {c: [] for c in CATEGORIES} for t in trials}
        with open(os.path.join(root, run, "actions.csv")) as f:
            for row in csv.DictReader(f):
                if row["action"] != "PRESS":
                    continue
                steps[int(row["trial"])][category(row)].append(int(row["step"]))
        for c in CATEGORIES:
            cells = []
            for upto in (250, 500, 750, 1000):
                m, ci = mean_ci([sum(1 for s in steps[t][c] if s <= upto) for t in trials])
                cells.append("%.1f" % m if upto < 1000 else "%.1f ± %.1f" % (m, ci))
            print("| %s | %s | %d | %s |" % (run, c, len(trials), " | ".join(cells)))
            for upto in range(25, 1001, 25):
                m, ci = mean_ci([sum(1 for s in steps[t][c] if s <= upto) for t in trials])
                curve_rows.append((run, c, upto, m, ci))
    if out_csv:
        with open(out_csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["run", "category", "step", "mean", "ci95"])
            w.writerows(curve_rows)


if __name__ == "__main__":
    main(sys.argv)
