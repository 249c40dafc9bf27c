#!/usr/bin/env python3
"""An independent check of ruda reproduce's claims.json: recomputes every pair's Mann-Whitney
test from the runs' summary.json values (task and container scores) with integer counting, and
Holm's adjustment within each claim, and compares. Standard library only (the CI image has no
scipy). Usage: check_claims.py REPRODUCTION_DIR"""
import itertools
import json
import math
import pathlib
import sys
from fractions import Fraction


def u_counts(m, n):
    """Number of arrangements of m a's and n b's with U = k (pairs where a beats b), k = 0..mn,
    by the recursion on the largest value, in exact integers."""
    table = {}

    def counts(i, j):
        if (i, j) in table:
            return table[(i, j)]
        if i == 0 or j == 0:
            result = [1] + [0] * (i * j)
        else:
            result = [0] * (i * j + 1)
            # the largest value is an a (beats all j b's) or a b
            for k, c in enumerate(counts(i - 1, j)):
                result[k + j] += c
            for k, c in enumerate(counts(i, j - 1)):
                result[k] += c
        table[(i, j)] = result
        return result

    return counts(m, n)


def mann_whitney(a, b):
    """Two-sided p: exact without ties (up to 50 a side), else normal with tie correction and
    continuity correction 0.5; returns (U of a, p)."""
    values = sorted(a + b)
    ranks = {}
    i = 0
    while i < len(values):
        j = i
        while j + 1 < len(values) and values[j + 1] == values[i]:
            j += 1
        ranks[values[i]] = (i + j + 2) / 2
        i = j + 1
    ties = len(set(values)) < len(values)
    u = sum(ranks[x] for x in a) - len(a) * (len(a) + 1) / 2
    m, n = len(a), len(b)
    if not ties and m <= 50 and n <= 50:
        counts = u_counts(m, n)
        total = sum(counts)
        k = round(u)
        below = Fraction(sum(counts[: k + 1]), total)
        above = Fraction(sum(counts[k:]), total)
        return u, min(1.0, float(2 * min(below, above)))
    mean = m * n / 2
    tie_term = sum(t ** 3 - t for t in (values.count(v) for v in set(values)))
    var = m * n / 12 * ((m + n + 1) - tie_term / ((m + n) * (m + n - 1)))
    z = (abs(u - mean) - 0.5) / math.sqrt(var) if var > 0 else 0
    return u, min(1.0, math.erfc(max(z, 0) / math.sqrt(2)))


def holm(p):
    order = sorted(range(len(p)), key=lambda k: p[k])
    adjusted = [0.0] * len(p)
    running = 0.0
    for rank, k in enumerate(order):
        running = max(running, min(1.0, (len(p) - rank) * p[k]))
        adjusted[k] = running
    return adjusted


def close(x, y):
    return abs(x - y) <= 1e-9 * max(1.0, abs(x), abs(y))


def main(folder):
    folder = pathlib.Path(folder)
    claims = json.loads((folder / "claims.json").read_text())
    assert isinstance(claims, list) and claims, "claims.json is not a non-empty list"
    # every finished run's final scores, by (task, variant), in seed order
    scores = {}
    for summary in sorted((folder / "runs").glob("*/summary.json")):
        s = json.loads(summary.read_text())
        scores.setdefault((s["task"], s["variant"]), []).append(
            (s["seed"], {"task_score": s["task_score"], "container_score": s["container_score"]}))
    checked = 0
    for claim in claims:
        for key in ("id", "status", "p", "p_adjusted", "threshold", "groups"):
            assert key in claim, f"claim {claim.get('id')} has no '{key}'"
        if claim["status"] == "not tested":
            assert claim["p"] is None and not claim["pairs"], claim["id"]
            continue
        p, recomputed = [], []
        for pair in claim["pairs"]:
            metric = pair["metric"]
            p.append(pair["p"])
            if metric not in ("task_score", "container_score"):
                recomputed.append(None)
                continue
            a = [v[metric] for _, v in sorted(scores[(pair["task"], pair["greater"])])]
            b = [v[metric] for _, v in sorted(scores[(pair["task"], pair["lesser"])])]
            u, pv = mann_whitney(a, b)
            assert close(u, pair["u"]), f"{claim['id']} {pair}: U {u}"
            assert close(pv, pair["p"]), f"{claim['id']} {pair}: p {pv} vs {pair['p']}"
            recomputed.append(pv)
            checked += 1
            for g in claim["groups"]:
                if g["task"] == pair["task"] and g["metric"] == metric and g["variant"] == pair["greater"]:
                    assert g["values"] == a, f"{claim['id']}: values of {pair['greater']}"
        adjusted = holm(p)
        for pair, adj in zip(claim["pairs"], adjusted):
            assert close(adj, pair["p_adjusted"]), f"{claim['id']}: Holm {adj} vs {pair['p_adjusted']}"
        assert close(max(p), claim["p"]) and close(max(adjusted), claim["p_adjusted"]), claim["id"]
        # the status follows from the pairs
        t = claim["threshold"]
        holds = all(x["direction"] == "as claimed" and x["p_adjusted"] < t for x in claim["pairs"])
        against = any(x["direction"] == "opposite" and x["p_adjusted"] < t for x in claim["pairs"])
        expected = "contradicted" if against else "holds" if holds else "not significant"
        assert claim["status"] == expected, f"{claim['id']}: {claim['status']} vs {expected}"
    assert checked > 0, "no pair on task or container score to check"
    print(f"{checked} pairs agree with an independent Mann-Whitney computation")


if __name__ == "__main__":
    main(sys.argv[1])
