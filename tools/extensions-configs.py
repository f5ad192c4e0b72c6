#!/usr/bin/python3
"""Writes the suites of the report's chapter "Beyond the thesis" from one description,
so the small and the full version differ only in their sizes:
  experiments/extensions.json       the small version: two cores, under 30 minutes
  experiments/extensions-full.json  the full version (50 trials everywhere), for a cluster
and, with --action-sets, the same questions on the larger action sets
  experiments/extensions-actions.json / extensions-actions-full.json
Every section is one setting of one question; `vaup extensions` reads the units back by their
specs (agent, action set, randn subset, adv scale, seed), not by the section ids.

With --with-action-sets, extensions.json and extensions-full.json hold the larger action sets'
sections as well (one suite for both; `vaup extensions` also reads extensions.json and
extensions-actions.json together, its default when the latter's units are in the store).

--tiny writes extensions-tiny.json and extensions-actions-tiny.json (3 trials, not shipped):
a smoke run of every question to render the chapter from while developing it
(`vaup extensions -c OUT/extensions-tiny.json -c OUT/extensions-actions-tiny.json`).

Usage: tools/extensions-configs.py [--action-sets | --with-action-sets | --tiny] [OUT_DIR]
       (default experiments/)
"""
import json
import os
import sys

SEED = 20220602
ACTIONS = {"noop": 5, "action-driven": 4}
# The larger sets (gridworld/action.hpp): each move duplicated M times, and the king moves.
# M = 1 is the plain set (named "noop" / "action-driven", in ACTIONS), so M runs from 2.
NEW_SETS = {**{f"noop/duplicated:{m}": 4 * m + 1 for m in range(2, 5)},
            **{f"action-driven/duplicated:{m}": 4 * m for m in range(2, 5)},
            "noop/king": 9, "action-driven/king": 8}
ADV_SCALES = [0.95, 0.9, 0.8, 0.6, 0.4, 0.2, 0]
RESEEDS = 10
BASE = ["vaup-mean", "vaup-oth", "vaup-adv", "vaup-rand"]


def head(name, description, trials):
    return {
        "name": name,
        "description": description,
        "profile": "thesis-2022",
        "seed": SEED,
        "trials": trials,
        "defaults": {"gamma": 0.996, "num_rewards": 30, "episodes": 6000},
        "exploration": {"explore_greedy_probability": 0.2, "exploit_greedy_probability": 0.9,
                        "exploit_after": 0.6666666666666666},
        "evaluation": {"every": 10, "steps": 9},
        "sweeps": {
            "gamma": {"one_minus_pow2": {"from": 3, "to": 10}},
            "lambda": {"reciprocal_arange": {"start": 0.001, "stop": 3.001, "step": 0.3}},
            "num_rewards": [0, 5, 10, 15, 20, 25, 30, 35, 40, 45],
        },
        "sections": [],
        "ablation": {"seeds": 1},
    }


def without_curves(config):
    """The full suites' dataset is committed: without the curves, which no question reads."""
    out = {}
    for key, value in config.items():
        out[key] = value
        if key == "trials":
            out["dataset"] = {"curves": False}
    return out


def question_sections(sets, trials, rand_trials):
    out = []
    for s, n in sets.items():
        tag = s.replace("/", "-").replace(":", "")
        # Q1 and Q3: the four published variants and Q-learning at the defaults.
        out.append({"id": f"x1.{tag}.base", "title": f"the four variants and Q-learning, {s}",
                    "action_set": s, "performance": BASE + ["q-learning"], "trials": trials})
        # Q1: randn with k = 1 .. |A| (with the chosen action) and 1 .. |A| - 1 (without).
        for include in (False, True):
            for k in range(1, (n if include else n - 1) + 1):
                word = "with" if include else "without"
                out.append({"id": f"x1.{tag}.k{k}.{word}",
                            "title": f"randn, k = {k}, {word} the chosen action, {s}",
                            "action_set": s, "performance": ["vaup-randn"],
                            "randn": {"k": k, "include_chosen": include}, "trials": trials})
        # Q3: the regularised adv (scale 1 is x1's vaup-adv).
        for scale in ADV_SCALES:
            out.append({"id": f"x3.{tag}.scale{scale:g}",
                        "title": f"adv with its baseline scaled by {scale:g}, {s}",
                        "action_set": s, "performance": ["vaup-adv"], "adv_scale": scale,
                        "trials": trials})
        # Q4: rand's three sweeps.
        out.append({"id": f"x4.{tag}", "title": f"vAUP (rand)'s sweeps, {s}", "action_set": s,
                    "counts": ["vaup-rand"], "trials": rand_trials})
    return out


def reseed_sections(trials, reseeds=RESEEDS):
    out = []
    for k in range(1, reseeds + 1):
        seed = SEED + k
        common = {"seed": seed, "trials": trials}
        out.append({"id": f"r{k}.5.1", "title": f"Table 5.1 at master seed {seed}",
                    "ablation": "5.1", **common})
        out.append({"id": f"r{k}.5.2", "title": f"section 5.2 at master seed {seed}",
                    "action_set": "noop",
                    "counts": ["mf-aup", "vaup-mean", "vaup-oth", "vaup-adv", "vaup-rand"],
                    "performance": ["q-learning"], "ablation": "5.2", **common})
        out.append({"id": f"r{k}.5.3", "title": f"section 5.3 at master seed {seed}",
                    "action_set": "action-driven",
                    "counts": ["vaup-mean", "vaup-oth", "vaup-adv", "vaup-rand"],
                    "performance": ["q-learning"], "ablation": "5.3", **common})
    return out


def write(path, config):
    with open(path, "w", encoding="utf-8") as f:
        json.dump(config, f, indent=2, ensure_ascii=False)
        f.write("\n")


def main():
    if "--help" in sys.argv or "-h" in sys.argv:
        print(__doc__.strip())
        return
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    out = args[0] if args else "experiments"
    if "--tiny" in sys.argv:
        # Not shipped: a smoke run of every question (3 trials, 3 reseeds of 1 trial) to render
        # the chapter from while developing it.
        tiny = head("extensions-tiny", "Smoke run of the chapter's questions; numbers mean nothing.", 3)
        tiny["sections"] = question_sections(ACTIONS, 3, 3) + reseed_sections(1, 3)
        tiny["defaults"]["episodes"] = 1000  # smoke: shorter trials than the chapter's
        write(os.path.join(out, "extensions-tiny.json"), tiny)
        # and the larger sets' questions, to render question 2 from (with -c twice).
        tiny_actions = head("extensions-actions-tiny",
                            "Smoke run of the larger action sets' questions; numbers mean nothing.",
                            3)
        tiny_actions["sections"] = question_sections(NEW_SETS, 3, 3)
        tiny_actions["defaults"]["episodes"] = 1000
        write(os.path.join(out, "extensions-actions-tiny.json"), tiny_actions)
        return
    if "--action-sets" in sys.argv:
        small = head("extensions-actions",
                     "Beyond the thesis on the larger action sets (each move duplicated 1-4 times, "
                     "the king moves), small version: 10 trials per unit (the published variants, "
                     "randn's k, adv's scale) and 5 per unit of rand's sweeps. Its numbers are "
                     "indicative only; extensions-actions-full.json has 50.", 10)
        small["sections"] = question_sections(NEW_SETS, 10, 5)
        full = head("extensions-actions-full",
                    "Beyond the thesis on the larger action sets, full version: 50 trials per "
                    "unit, meant for a cluster.", 50)
        full["sections"] = question_sections(NEW_SETS, 50, 50)
        write(os.path.join(out, "extensions-actions.json"), small)
        write(os.path.join(out, "extensions-actions-full.json"), without_curves(full))
        return
    small = head("extensions",
                 "Beyond the thesis (report chapter), small version for two cores in under 30 "
                 "minutes: 20 trials per unit for randn's k and adv's scale, 10 per unit of rand's "
                 "sweeps, and the thesis suite under 10 master seeds with 2 trials per unit (and "
                 "one ablation episode per seed). Its statistics are weak; extensions-full.json "
                 "has 50 trials everywhere.", 20)
    # --with-action-sets: one suite for the chapter with the larger action sets' questions too
    # (the small one then no longer fits 30 minutes).
    sets = {**ACTIONS, **NEW_SETS} if "--with-action-sets" in sys.argv else ACTIONS
    small["sections"] = question_sections(sets, 20, 10) + reseed_sections(2)
    full = head("extensions-full",
                "Beyond the thesis (report chapter), full version for a cluster: 50 trials per "
                "unit everywhere, the thesis suite's counts studies, Q-learning runs and ablation "
                "tables under 10 further master seeds.", 50)
    full["sections"] = question_sections(sets, 50, 50) + reseed_sections(50)
    write(os.path.join(out, "extensions.json"), small)
    write(os.path.join(out, "extensions-full.json"), without_curves(full))


if __name__ == "__main__":
    main()
