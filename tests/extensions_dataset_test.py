#!/usr/bin/python3
"""The committed chapter "Beyond the thesis" against the committed dataset of its runs.

report/data/extensions.json (the record `vaup extensions --write` wrote, which the report
renders) must come from the runs whose dataset is committed as report/data/extensions-full/
(`vaup run -c experiments/extensions-full.json -c experiments/extensions-actions-full.json
--data report/data/extensions-full`): the same configs, every file as its manifest lists it,
every run's tallies (questions 1-3) equal to one performance row of the master seed, every
homogeneity test's tallies (question 4) equal to the counts rows of its sweep, and no
performance row of the master seed that the record left out. Usage: extensions_dataset_test.py
SOURCE_DIR
"""
import hashlib
import json
import os
import sys


def fail(message):
    print(f"extensions_dataset: {message}")
    sys.exit(1)


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    record_path = os.path.join(root, "report/data/extensions.json")
    data = os.path.join(root, "report/data/extensions-full")
    with open(record_path, encoding="utf-8") as f:
        record = json.load(f)
    with open(os.path.join(data, "manifest.json"), encoding="utf-8") as f:
        manifest = json.load(f)
    for entry in manifest["files"]:
        path = os.path.join(data, entry["name"])
        with open(path, "rb") as f:
            digest = hashlib.sha256(f.read()).hexdigest()
        if digest != entry["sha256"]:
            fail(f"{path}: not the file its manifest lists (sha256 {digest}, listed {entry['sha256']})")

    def load(name):
        with open(os.path.join(data, name), encoding="utf-8") as f:
            return json.load(f)

    listed = {entry["name"] for entry in manifest["files"]}
    for name in sorted(os.listdir(data)):
        if name not in listed and name not in ("manifest.json", "README.md"):
            fail(f"{os.path.join(data, name)}: in the directory but not in its manifest")
    with open(os.path.join(data, "README.md"), "rb") as f, \
            open(os.path.join(root, "report/data/README.md"), "rb") as g:
        if f.read() != g.read():
            fail(f"{data}/README.md is not the codebook report/data/README.md (the copy vaup "
                 "writes beside every dataset: copy it there)")

    provenance = load("provenance.json")
    configs = " + ".join(c["file"] for c in provenance["configs"])
    if record["config"] != configs:
        fail(f"the record measured {record['config']!r}, the dataset holds {configs!r}")
    for c in provenance["configs"]:  # the configs as committed are the ones that ran
        with open(os.path.join(root, c["file"]), "rb") as f:
            h = 0xcbf29ce484222325  # FNV-1a, 64 bits, as provenance.json's "hash"
            for byte in f.read():
                h = ((h ^ byte) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
        if f"{h:016x}" != c["hash"]:
            fail(f"{c['file']}: hash {h:016x}, the dataset was written from {c['hash']}")
    seed = record["seed"]
    # Rows of performance units (a counts agent's curve row comes from its lambda sweep's unit
    # at the default lambda: study "counts"; the record reads the performance units).
    performance = [r for r in load("performance.json")["rows"]
                   if r["settings"]["seed"] == seed and r["study"] == "performance"]
    counts = [r for r in load("counts.json")["rows"] if r["settings"]["seed"] == seed]

    def run_key(action_set, agent, env, k, include, scale):
        return (action_set, agent, env, k, bool(include), float(scale))

    rows = {}
    for r in performance:
        s = r["settings"]
        key = run_key(r["action_set"], r["agent"], r["env"], s["randn_k"],
                      s["randn_include_chosen"], s["adv_scale"])
        if key in rows:
            fail(f"two performance rows of the master seed for {key}")
        rows[key] = r
    seen = set()
    for run in record["runs"]:
        key = run_key(run["action_set"], run["agent"], run["env"], run["randn_k"],
                      run["include_chosen"], run["adv_scale"])
        if key not in rows:
            fail(f"the record's run {key} has no performance row in {data}")
        if rows[key]["tallies"] != run["tallies"]:
            fail(f"run {key}: tallies {run['tallies']} in the record, "
                 f"{rows[key]['tallies']} in the dataset")
        seen.add(key)
    left = sorted(set(rows) - seen)
    if left:
        fail(f"{len(left)} performance rows of the master seed are not in the record, e.g. {left[0]}")

    for test in record["homogeneity"]:
        sweep = [r for r in counts
                 if (r["action_set"], r["agent"], r["env"], r["param"]) ==
                 (test["action_set"], test["agent"], test["env"], test["param"])]
        if test["param"] == "num_rewards":  # |R| = 0 is Q-learning: left out of the test
            sweep = [r for r in sweep if r["value"] != 0]
        sweep.sort(key=lambda r: r["index"])
        if [r["tallies"] for r in sweep] != test["tallies"]:
            fail(f"homogeneity {test['action_set']} {test['env']} {test['param']}: the record's "
                 f"tallies are not the dataset's {len(sweep)} counts rows")
    print(f"extensions_dataset: {len(record['runs'])} runs and {len(record['homogeneity'])} "
          f"homogeneity tests of {record_path} match {data} "
          f"({len(manifest['files'])} files as listed)")


if __name__ == "__main__":
    main()
