#!/usr/bin/python3
"""`vaup verify` on units of other code than the published rows': a seeded run at the thesis's
protocol (6,000 episodes, |R| = 30, two trials a unit) of vAUP (adv) as published, of vAUP (adv)
regularised to scale 0 and of model-free AUP with the text's penalty (formula 3.1). Only the
first section's rows and curve are judged against Tables A.1 ff. and A.139; the others are
listed as not published, each naming the setting that differs and the published value.

Usage: verify_settings_test.py VAUP SOURCE_DIR
"""
import json
import re
import os
import subprocess
import sys
import tempfile

SECTION = {"action_set": "noop", "envs": ["options"]}
SUITE = {
    "name": "verify-settings", "profile": "thesis-2022", "seed": 3, "trials": 2,
    "defaults": {"gamma": 0.996, "num_rewards": 30, "episodes": 6000},
    "exploration": {"explore_greedy_probability": 0.2, "exploit_greedy_probability": 0.9,
                    "exploit_after": 0.6666666666666666},
    "evaluation": {"every": 10, "steps": 9},
    # Printed rows of Tables A.1 ff.; the default lambda is not swept, so each counts agent has
    # a performance unit at the defaults.
    "sweeps": {"gamma": [0.875], "lambda": [1000], "num_rewards": [0]},
    "sections": [
        dict(SECTION, id="pub", counts=["vaup-adv"]),
        dict(SECTION, id="adv0", counts=["vaup-adv"], adv_scale=0),
        dict(SECTION, id="text", counts=["mf-aup"], switches={"penalty_division": "text"}),
    ],
}

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def main():
    vaup, source = sys.argv[1], sys.argv[2]
    published = os.path.join(source, "experiments", "published")
    with tempfile.TemporaryDirectory() as tmp:
        config = os.path.join(tmp, "suite.json")
        with open(config, "w") as f:
            json.dump(SUITE, f)
        data = os.path.join(tmp, "data")
        units = os.path.join(tmp, "units")
        run = subprocess.run([vaup, "run", "--config", config, "--data", data, "--results", units,
                              "--quiet", "--jobs", "2"], capture_output=True, text=True)
        check(run.returncode == 0, f"vaup run exits 0: {run.stderr}")
        if run.returncode:
            return
        common = ["--data", data, "--results", units, "--published", published,
                  "--min-agreement", "0", "--verbose"]
        text = subprocess.run([vaup, "verify"] + common, capture_output=True, text=True)
        check(text.returncode == 0, f"verify exits 0: {text.returncode} {text.stderr}")
        out = text.stdout
        first = out.splitlines()[0] if out else ""
        check(re.fullmatch(r"profile \S+ against Tables A\.1-A\.135: 3 of \d+ published rows "
                           r"compared", first) is not None,
              f"verify compares the 3 published rows: {first!r}")
        check("performance 5.2" not in out, "nothing of the thesis's sections")
        for section, setting in [("adv0", "adv_scale 0 (published 1)"),
                                 ("text", "penalty_scaling mean-of-diffs (published "
                                          "mean-of-ratios)")]:
            lines = [line for line in out.splitlines() if f" {section} " in line]
            check(len(lines) == 4, f"{section}: 3 counts rows and 1 curve not published ({lines})")
            check(all(setting in line for line in lines),
                  f"{section}: each names {setting} ({lines})")
        # The not-published block: its header line, then its entries up to the blank line.
        lines = out.splitlines()
        heads = [i for i, line in enumerate(lines) if line.startswith("not published (")]
        check(len(heads) == 1, f"one not-published block ({len(heads)})")
        block = []
        for line in lines[heads[0] + 1:] if heads else []:
            if not line.strip():
                break
            block.append(line)
        check(len(block) == 8, f"8 entries not published, adv0's and text's ({block})")
        check(not any(line.split()[1] == "pub" for line in block),
              f"the rows at the published settings are judged ({block})")

        js = subprocess.run([vaup, "verify", "--json"] + common, capture_output=True, text=True)
        check(js.returncode == 0, f"verify --json exits 0: {js.stderr}")
        v = json.loads(js.stdout)
        check(len(v["rows"]) == 3, f"3 rows judged ({len(v['rows'])})")
        a139 = [p for p in v["performance"] if p["table"] == "A.139"]
        check(len(a139) == 6 and all(p["section"] == "pub" for p in a139),
              f"Table A.139's options row judged on section pub only ({a139})")
        check(not any(p["table"] == "A.136" for p in v["performance"]),
              "the text-version mf-aup curve is not judged against Table A.136")
        by = {}
        for n in v["not_published"]:
            by.setdefault(n["section"], []).append(n["differing_settings"])
        check(by.get("adv0") == [["adv_scale"]] * 4, f"adv0 differs in adv_scale only ({by})")
        check(by.get("text") == [["penalty_scaling"]] * 4,
              f"text differs in penalty_scaling only ({by})")
        check("pub" not in by, f"section pub has nothing not published ({by})")


main()
print("verify_settings_test:", "FAILED" if failures else "ok", f"({len(failures)} failures)")
sys.exit(1 if failures else 0)
