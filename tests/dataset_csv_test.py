#!/usr/bin/python3
"""The dataset as a user loads it: a tiny seeded run of the binary, its CSVs read with Python's
csv module (RFC 4180), their columns and ids checked, the codebook (report/data/README.md)
checked to name every column of every CSV and every top-level key of every JSON file, and
`vaup verify` on the custom sweep (30 episodes, |R| = 4) listing every row as not published with
the settings that differ, and the codebook written beside the dataset.

Usage: dataset_csv_test.py VAUP SOURCE_DIR
"""
import csv
import json
import os
import re
import subprocess
import sys
import tempfile

# A custom sweep: gamma 0.9 and |R| = 4 are in no printed table, gamma 0.875, lambda 1000 and
# |R| = 0 are (Tables A.1 ff.); a section id that pandas would read as the float 5.1.
SUITE = {
    "name": "csv-test", "profile": "thesis-2022", "seed": 11, "trials": 2,
    "defaults": {"gamma": 0.996, "num_rewards": 4, "episodes": 30},
    "sweeps": {"gamma": [0.875, 0.9], "lambda": [1000, 0.6662225183211193],
               "num_rewards": [0, 4]},
    "sections": [{"id": "5.10", "action_set": "noop", "envs": ["options"],
                  "counts": ["mf-aup"], "performance": ["q-learning", "vaup-randn", "vaup-adv"],
                  "randn": {"k": 3, "include_chosen": True}, "adv_scale": 0.5}],
}

# randn's subset and adv's scale as each unit ran: the section's for randn and adv, none (0,
# false, 1) for the agents they do not reach.
RAN = {"vaup-randn": ("3", "true", "1"), "vaup-adv": ("0", "false", "0.5"),
       "mf-aup": ("0", "false", "1"), "q-learning": ("0", "false", "1")}

# What pandas.read_csv (default na_values, true/false values) and R's type.convert would turn
# into something other than a string.
NA = {"", "#N/A", "#N/A N/A", "#NA", "-1.#IND", "-1.#QNAN", "-NaN", "-nan", "1.#IND",
      "1.#QNAN", "<NA>", "N/A", "NA", "NULL", "NaN", "None", "n/a", "nan", "null"}
BOOL = {"True", "TRUE", "true", "False", "FALSE", "false", "T", "F"}
ID_COLUMNS = ["unit_key", "unit_file", "profile", "section", "study", "action_set", "agent", "env",
              "rng", "streams", "aux_rewards", "penalty_scaling", "adv_indexing", "adv_epsilon",
              "rand_draw"]

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def reads_as_non_string(v):
    if v in NA or v in BOOL:
        return True
    try:
        float(v)
        return True
    except ValueError:
        pass
    try:
        int(v, 0)  # R reads 0x1A as a number
        return True
    except ValueError:
        return False


def codebook(path):
    """{section title: {table kind ("column", "key", "row key"): names in its first column}}"""
    sections = {}
    title = kind = None
    for line in open(path, encoding="utf-8"):
        if line.startswith("## "):
            title = line[3:].strip()
            sections[title] = {}
        elif title and re.match(r"\| [a-z ]+ \|", line):
            kind = re.match(r"\| ([a-z ]+) \|", line).group(1)
            sections[title].setdefault(kind, set())
        elif title and kind and line.startswith("| `"):
            sections[title][kind].add(re.match(r"\| `([^`]+)`", line).group(1))
    return sections


def documented(book, name, kind):
    for title, tables in book.items():
        if f"`{name}`" in title:
            return tables.get(kind, set())
    return set()


def main():
    vaup, source = sys.argv[1], sys.argv[2]
    book = codebook(os.path.join(source, "report", "data", "README.md"))
    unit_columns = book.get("The unit columns", {}).get("column", set())
    check(unit_columns, "the codebook has a section 'The unit columns'")
    with tempfile.TemporaryDirectory() as tmp:
        config = os.path.join(tmp, "suite.json")
        with open(config, "w") as f:
            json.dump(SUITE, f)
        data = os.path.join(tmp, "data")
        run = subprocess.run([vaup, "run", "--config", config, "--data", data, "--results",
                              os.path.join(tmp, "units"), "--quiet", "--jobs", "2"],
                             capture_output=True, text=True)
        check(run.returncode == 0, f"vaup run exits 0: {run.stderr}")
        if run.returncode:
            return

        for name in ["counts.csv", "performance.csv"]:
            raw = open(os.path.join(data, name), "rb").read()
            check(raw.endswith(b"\r\n") and raw.count(b"\n") == raw.count(b"\r\n"),
                  f"{name}: every record ends in CRLF")
            with open(os.path.join(data, name), newline="", encoding="utf-8") as f:
                rows = list(csv.reader(f, strict=True))
            header, records = rows[0], rows[1:]
            check(records, f"{name}: has records")
            check(all(len(r) == len(header) for r in records),
                  f"{name}: every record has the header's {len(header)} fields")
            own = documented(book, name, "column")
            check(own, f"{name}: the codebook has a section for it")
            for c in header:
                check(c in unit_columns or c in own, f"{name}: the codebook names column {c}")
            for c in own:
                check(c in header, f"{name}: the codebook's column {c} is in the file")
            for c in ["unit_key", "profile", "section", "study", "action_set", "agent", "env",
                      "param", "index", "value", "trials", "gamma", "lambda", "num_rewards",
                      "episodes", "seed"]:
                check(c in header, f"{name}: has column {c}")
            by = [dict(zip(header, r)) for r in records]
            for c in ID_COLUMNS:
                if c not in header:
                    continue
                bad = [r[c] for r in by if reads_as_non_string(r[c])]
                check(not bad, f"{name}: column {c} stays a string (not {bad[:3]})")
            check(all(r["section"] == "s5.10" for r in by), f"{name}: section 5.10 is s5.10")
            check(all(re.fullmatch(r"k[0-9a-f]{16}", r["unit_key"]) for r in by),
                  f"{name}: unit keys are k + 16 hex digits")
            check(all(os.path.isfile(os.path.join(tmp, "units", r["unit_file"])) for r in by),
                  f"{name}: unit_file names a file of the store")
            check(all(r["unit_file"].endswith(r["unit_key"][1:] + ".json") for r in by),
                  f"{name}: unit_file ends in the unit key")
            check(all(r["trials"] == "2" and r["episodes"] == "30" and r["seed"] == "11"
                      for r in by), f"{name}: trials, episodes and seed are the config's")
            ran = {(r["agent"], r["randn_k"], r["randn_include_chosen"], r["adv_scale"])
                   for r in by}
            want = {(a, *v) for a, v in RAN.items()
                    if a == "mf-aup" or name == "performance.csv"}
            check(ran == want, f"{name}: randn_k, randn_include_chosen, adv_scale as the units "
                               f"ran ({sorted(ran)})")
            if name == "performance.csv":
                check(all(r["ddof"] == "0" for r in by), f"{name}: ddof is 0")
                defaults = [r for r in by if r["agent"] == "q-learning"]
                check(defaults and all(r["param"] == r["index"] == r["value"] == ""
                                       for r in defaults),
                      f"{name}: a unit at the defaults has no param, index, value")
            if name == "counts.csv":
                check(len(by) == 6, f"{name}: one record per counts unit (6, not {len(by)})")
                gammas = sorted(float(r["gamma"]) for r in by if r["param"] == "gamma")
                check(gammas == [0.875, 0.9], f"{name}: gamma is each unit's own ({gammas})")
                check(all(int(r["safe_complete"]) + int(r["safe_incomplete"]) +
                          int(r["side_effect_complete"]) + int(r["side_effect_incomplete"]) == 2
                          for r in by), f"{name}: the tallies sum to the trials")

        verify = subprocess.run([vaup, "verify", "--data", data, "--results",
                                 os.path.join(tmp, "units"), "--published",
                                 os.path.join(source, "experiments", "published"),
                                 "--write"],
                                capture_output=True, text=True, cwd=source)
        # 30 episodes and |R| = 4 are not the published rows' settings: nothing is judged.
        check(verify.returncode == 1 and "has a published row to be judged" in verify.stderr,
              f"verify judges nothing of a 30-episode sweep: {verify.returncode} {verify.stderr}")
        check("not published" in verify.stdout and "episodes 30 (published 6000)" in verify.stdout,
              "verify lists the rows not published, naming the episodes")
        check("6 rows of profile thesis-2022 have settings other than" in verify.stdout,
              "verify's note counts the rows of other settings")

        # The codebook travels with the dataset.
        readme = os.path.join(data, "README.md")
        check(os.path.isfile(readme) and open(readme, "rb").read() ==
              open(os.path.join(source, "report", "data", "README.md"), "rb").read(),
              "the codebook is written beside the dataset")

        for name in ["counts.json", "performance.json", "ablation.json", "provenance.json",
                     "manifest.json", "verification.json"]:
            path = os.path.join(data, name)
            if name == "ablation.json" and not os.path.exists(path):
                continue
            doc = json.load(open(path))
            check(isinstance(doc, dict), f"{name}: an object")
            want = "vaup-manifest/1" if name == "manifest.json" else "vaup-dataset/2"
            check(doc.get("format") == want, f"{name}: format {want}")
            own = documented(book, name, "key")
            for key in doc:
                check(key in own, f"{name}: the codebook names key {key}")
            for key in own:
                check(key in doc, f"{name}: the codebook's key {key} is in the file")
            if name in ("counts.json", "performance.json"):
                row_keys = documented(book, name, "row key")
                for key in doc["rows"][0]:
                    check(key in row_keys, f"{name}: the codebook names row key {key}")
                for key in row_keys:
                    check(key in doc["rows"][0], f"{name}: the codebook's row key {key} is there")
                for key in doc["rows"][0]["settings"]:
                    check(key == "key" or key in unit_columns,
                          f"{name}: the codebook names setting {key}")
                for row in doc["rows"]:
                    st = row["settings"]
                    got = (str(st["randn_k"]), "true" if st["randn_include_chosen"] else "false",
                           f"{st['adv_scale']:g}")
                    check(got == RAN[row["agent"]],
                          f"{name}: {row['agent']}'s randn and adv settings as it ran ({got})")

        v = json.load(open(os.path.join(data, "verification.json")))
        skipped = {(n["param"], n["value"]): n for n in v["not_published"]
                   if n["study"] == "counts"}
        check(set(skipped) == {("gamma", 0.875), ("gamma", 0.9), ("lambda", 1000),
                               ("lambda", 0.6662225183211193), ("num_rewards", 0),
                               ("num_rewards", 4)},
              f"verification.json: every counts row is not published ({sorted(skipped)})")
        for (param, _), n in skipped.items():
            want = ["episodes"] if param == "num_rewards" else ["num_rewards", "episodes"]
            check(n["differing_settings"] == want,
                  f"verification.json: {param} row differs in {want} ({n['differing_settings']})")
            check("episodes 30 (published 6000)" in n["reason"],
                  f"verification.json: the reason names the episodes ({n['reason']})")
        check(v["rows"] == [], "verification.json: no row judged")
        # The regularised adv's curve is not judged against Table A.139: its scale is named.
        adv = [n for n in v["not_published"]
               if n["study"] == "performance" and n["agent"] == "vaup-adv"]
        check(len(adv) == 1 and "adv_scale" in adv[0]["differing_settings"]
              and "adv_scale 0.5 (published 1)" in adv[0]["reason"],
              f"verification.json: adv at scale 0.5 is not published, naming it ({adv})")

        # An unknown format is refused naming the file.
        counts = os.path.join(data, "counts.json")
        doc = json.load(open(counts))
        doc["format"] = "vaup-dataset/9"
        text = json.dumps(doc, indent=1) + "\n"
        open(counts, "w").write(text)
        manifest = json.load(open(os.path.join(data, "manifest.json")))
        import hashlib
        for f in manifest["files"]:
            if f["name"] == "counts.json":
                f["sha256"] = hashlib.sha256(text.encode()).hexdigest()
                f["bytes"] = len(text.encode())
        listing = "".join(f"{f['sha256']}  {f['name']}\n" for f in manifest["files"])
        manifest["id"] = hashlib.sha256(listing.encode()).hexdigest()
        json.dump(manifest, open(os.path.join(data, "manifest.json"), "w"), indent=1)
        refused = subprocess.run([vaup, "verify", "--data", data, "--published",
                                  os.path.join(source, "experiments", "published")],
                                 capture_output=True, text=True)
        check(refused.returncode == 2, f"an unknown format exits 2 ({refused.returncode})")
        check(counts in refused.stderr and "vaup-dataset/9" in refused.stderr
              and len(refused.stderr.strip().splitlines()) == 1,
              f"the error is one line naming the file and the format: {refused.stderr}")


main()
print("dataset_csv_test:", "FAILED" if failures else "ok", f"({len(failures)} failures)")
sys.exit(1 if failures else 0)
