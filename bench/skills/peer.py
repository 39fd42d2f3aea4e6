#!/usr/bin/env python3
"""Time the peers on the CPDs of the Rust inference benchmark.

Reads the skill file and the queries that `cargo bench -p skills --bench inference` exports
(IS2L_BENCH_SKILL, IS2L_BENCH_QUERIES), builds each network in pyAgrum and pgmpy with the same
CPDs (counts + the skill's Dirichlet prior alpha), answers every query with all parents observed
(argmax of the four movement children), checks the answers against Rust's, and prints the median
time per query side by side with the Rust medians parsed from the bench output.
"""

import argparse
import json
import re
import statistics
import sys
import time

import numpy as np

CHILDREN = ["move_dist", "move_orien", "move_inclin", "next_openness"]


def load_networks(path):
    with open(path) as f:
        skill = json.load(f)
    alpha = skill["config"]["prior"]
    networks = {}
    for kind, net in skill["networks"].items():
        cards = {v["name"]: len(v["values"]) for v in net["parents"] + net["children"]}
        cpds = {}
        for cpd in net["cpds"]:
            parents = cpd["parents"]
            card = cards[cpd["child"]]
            shape = [cards[p] for p in parents]
            configs = int(np.prod(shape)) if shape else 1
            counts = np.zeros((configs, card))
            for row in cpd["rows"]:
                index = 0
                for p, v in zip(parents, row["parents"]):
                    index = index * cards[p] + v
                counts[index] = row["counts"]
            probabilities = (counts + alpha) / (counts.sum(axis=1, keepdims=True) + alpha * card)
            cpds[cpd["child"]] = (parents, shape, card, probabilities, counts)
        networks[kind] = (cards, cpds, [v["name"] for v in net["parents"]])
    return networks


def median_us(samples):
    return statistics.median(samples) * 1e6


def time_queries(answer, queries, repeat):
    times = []
    answers = []
    for _ in range(repeat):
        for q in queries:
            start = time.perf_counter()
            a = answer(q)
            times.append(time.perf_counter() - start)
            answers.append(a)
    return times, answers[: len(queries)]


def table_lookup(networks):
    """The peer floor: a plain argmax table in Python (what the Rust code does)."""
    tables = {}
    for kind, (cards, cpds, _) in networks.items():
        tables[kind] = {c: (p, np.argmax(counts, axis=1), counts.sum(axis=1) > 0) for c, (p, _, _, _, counts) in cpds.items()}

    def answer(q):
        cards = networks[q["network"]][0]
        out = []
        for child in CHILDREN:
            parents, best, _ = tables[q["network"]][child]
            index = 0
            for p in parents:
                index = index * cards[p] + q["evidence"][p]
            out.append(int(best[index]))
        return out

    return answer


def pyagrum_engine(networks):
    import pyagrum as gum

    models = {}
    for kind, (cards, cpds, parent_names) in networks.items():
        bn = gum.BayesNet(kind)
        for name in parent_names + CHILDREN:
            bn.add(gum.RangeVariable(name, name, 0, cards[name] - 1))
        for child, (parents, shape, card, probabilities, _) in cpds.items():
            for p in parents:
                bn.addArc(p, child)
        for child, (parents, shape, card, probabilities, _) in cpds.items():
            cpt = bn.cpt(child)
            # The tensor's numpy axes are cpt.names reversed; arrange ours to match.
            ours = probabilities.reshape(shape + [card])
            order = list(parents) + [child]
            axes = [order.index(n) for n in reversed(cpt.names)]
            cpt[:] = np.ascontiguousarray(ours.transpose(axes))
        ie = gum.LazyPropagation(bn)
        models[kind] = (bn, ie)

    def answer(q):
        bn, ie = models[q["network"]]
        ie.setEvidence({k: int(v) for k, v in q["evidence"].items()})
        ie.makeInference()
        return [int(np.argmax(ie.posterior(c).toarray())) for c in CHILDREN]

    return answer


def pgmpy_engine(networks):
    try:
        from pgmpy.models import DiscreteBayesianNetwork as Network
    except ImportError:  # pgmpy < 1.0
        from pgmpy.models import BayesianNetwork as Network
    from pgmpy.factors.discrete import TabularCPD
    from pgmpy.inference import VariableElimination

    models = {}
    for kind, (cards, cpds, parent_names) in networks.items():
        edges = [(p, c) for c, (parents, *_rest) in cpds.items() for p in parents]
        model = Network(edges)
        for name in parent_names:
            if name not in model.nodes():
                model.add_node(name)
            model.add_cpds(TabularCPD(name, cards[name], [[1.0 / cards[name]]] * cards[name]))
        for child, (parents, shape, card, probabilities, _) in cpds.items():
            model.add_cpds(
                TabularCPD(child, card, probabilities.T.tolist(), evidence=parents, evidence_card=shape)
            )
        models[kind] = VariableElimination(model)

    def answer(q):
        engine = models[q["network"]]
        evidence = {k: int(v) for k, v in q["evidence"].items()}
        out = []
        for c in CHILDREN:
            factor = engine.query([c], evidence=evidence, show_progress=False)
            out.append(int(np.argmax(factor.values)))
        return out

    return answer


def rust_medians(path):
    """Medians (µs) of the divan lines `├─ coarse  fastest │ slowest │ median │ ...`."""
    units = {"ns": 1e-3, "µs": 1.0, "us": 1.0, "ms": 1e3, "s": 1e6}
    medians = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"^\s*[├╰]─\s+(\w+)\s+(.*)$", line)
            if not m:
                continue
            cells = [c.strip() for c in m.group(2).split("│")]
            if len(cells) < 3:
                continue
            value, unit = cells[2].split()
            medians[m.group(1)] = float(value) * units[unit]
    return medians


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--skill", required=True)
    parser.add_argument("--queries", required=True)
    parser.add_argument("--rust", required=True, help="the output of the Rust inference bench")
    parser.add_argument("--per-bucket", type=int, default=50, help="queries per bucket and peer")
    parser.add_argument("--json", help="also write the figures here")
    args = parser.parse_args()

    networks = load_networks(args.skill)
    with open(args.queries) as f:
        all_queries = json.load(f)
    rust = rust_medians(args.rust)
    engines = {"python table lookup": table_lookup(networks)}
    for name, make in [("pyAgrum LazyPropagation", pyagrum_engine), ("pgmpy VariableElimination", pgmpy_engine)]:
        try:
            engines[name] = make(networks)
        except Exception as e:  # report a missing peer, keep the others
            print(f"{name}: unavailable ({e})", file=sys.stderr)

    results = {}
    for bucket in ["coarse", "fine", "fallback"]:
        queries = [q for q in all_queries if q["bucket"] == bucket][: args.per_bucket]
        row = {"rust_us": rust.get(bucket)}
        for name, engine in engines.items():
            times, answers = time_queries(engine, queries, 1 if "lookup" not in name else 20)
            # With all parents observed the peers' argmax is the exact-configuration argmax; the
            # Rust fallback pools neighbours instead, so agreement is only expected on seen ones.
            exact = [(a, q["rust_answer"]) for a, q in zip(answers, queries) if not q["fallback"]]
            agree = sum(1 for a, r in exact if a == r)
            row[name] = {"median_us": median_us(times), "agree": f"{agree}/{len(exact)}"}
        results[bucket] = row

    print(f"{'query (all parents observed)':<30} {'Rust':>10} " + " ".join(f"{n:>28}" for n in engines))
    for bucket, row in results.items():
        rust_us = row["rust_us"]
        cells = []
        for name in engines:
            peer = row[name]["median_us"]
            ratio = f" ({peer / rust_us:,.0f}x)" if rust_us else ""
            cells.append(f"{peer:>14,.1f} µs{ratio:>10}")
        rust_cell = f"{rust_us:.3f} µs" if rust_us else "n/a"
        print(f"{bucket:<30} {rust_cell:>10} " + " ".join(f"{c:>28}" for c in cells))
    for bucket, row in results.items():
        agree = ", ".join(f"{n}: {row[n]['agree']}" for n in engines)
        print(f"answers equal to Rust's on seen configurations ({bucket}): {agree}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)


if __name__ == "__main__":
    main()
