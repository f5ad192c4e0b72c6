#!/usr/bin/python3
"""The dataset as a user loads it: a tiny seeded run of the binary, its CSVs read with Python's
csv module (RFC 4180), their columns and ids checked, performance.csv's one record per unit and
curves.csv joined back to it on unit_key, the codebook (report/data/README.md) checked to name
every column of every CSV and every top-level key of every JSON file, and `vaup verify` on the
custom sweep (30 episodes, |R| = 4) listing every row as not published with the settings that
differ, and the codebook written beside the dataset. Then the same suite with "dataset":
{"curves": false} from the same store (no curves.csv, the same units and tallies), two configs
that disagree on it (exit 2), and datasets of an unknown format and of format 2 refused.

Usage: dataset_csv_test.py VAUP SOURCE_DIR
"""
import csv
import hashlib
import json
import os
import re
import shutil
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

# Top-level keys only a dataset without curves has.
OFF_ONLY_KEYS = {"performance.json": {"curves"}}
# Keys only a partial dataset (a --section run while other sections are still to run) has.
PARTIAL_ONLY_KEYS = {"provenance.json": {"sections", "only"}}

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

        tables = {}
        for name in ["counts.csv", "performance.csv", "curves.csv"]:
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
            by = [dict(zip(header, r)) for r in records]
            tables[name] = (header, by)
            check(all(re.fullmatch(r"k[0-9a-f]{16}", r["unit_key"]) for r in by),
                  f"{name}: unit keys are k + 16 hex digits")
            if name == "curves.csv":
                check(header == ["unit_key", "point", "episode", "mean", "std", "ddof"],
                      f"{name}: keyed by unit_key alone ({header})")
                check(all(r["ddof"] == "0" for r in by), f"{name}: ddof is 0")
                continue
            for c in ["unit_key", "profile", "section", "study", "action_set", "agent", "env",
                      "param", "index", "value", "trials", "gamma", "lambda", "num_rewards",
                      "episodes", "seed"]:
                check(c in header, f"{name}: has column {c}")
            for c in ID_COLUMNS:
                if c not in header:
                    continue
                bad = [r[c] for r in by if reads_as_non_string(r[c])]
                check(not bad, f"{name}: column {c} stays a string (not {bad[:3]})")
            check(all(r["section"] == "s5.10" for r in by), f"{name}: section 5.10 is s5.10")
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
                check("ddof" not in header and "point" not in header,
                      f"{name}: no point columns ({header})")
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

        check_per_unit_tables(data, tables)

        verify = subprocess.run([vaup, "verify", "--data", data, "--results",
                                 os.path.join(tmp, "units"), "--published",
                                 os.path.join(source, "experiments", "published"),
                                 "--write", "--verbose"],
                                capture_output=True, text=True, cwd=source)
        # 30 episodes and |R| = 4 are not the published rows' settings: nothing is judged, a
        # usage error (exit 2) naming the suites that can be.
        check(verify.returncode == 2 and "has a published row to be judged" in verify.stderr
              and "suites that can be verified: experiments/thesis.json" in verify.stderr,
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
            want = "vaup-manifest/1" if name == "manifest.json" else "vaup-dataset/3"
            check(doc.get("format") == want, f"{name}: format {want}")
            own = documented(book, name, "key")
            for key in doc:
                check(key in own, f"{name}: the codebook names key {key}")
            for key in own - OFF_ONLY_KEYS.get(name, set()) - PARTIAL_ONLY_KEYS.get(name, set()):
                check(key in doc, f"{name}: the codebook's key {key} is in the file")
            check(not PARTIAL_ONLY_KEYS.get(name, set()) & set(doc),
                  f"{name}: a whole dataset has no key of a partial one")
            check(not OFF_ONLY_KEYS.get(name, set()) & set(doc),
                  f"{name}: with curves, no key of a dataset without them")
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

        # An unknown format and format 2 are refused naming the file (and format 2 what writes
        # it again).
        for fmt, says in [("vaup-dataset/9", "is not a format this vaup reads"),
                          ("vaup-dataset/2", "written by an older vaup")]:
            refused_format(vaup, source, data, fmt, says)

        without_curves(vaup, source, tmp, book, data)
        disagreeing_configs(vaup, tmp)


def reseal(data, name, text):
    """Rewrites `name` in `data` with `text` and the manifest to match."""
    open(os.path.join(data, name), "w").write(text)
    manifest = json.load(open(os.path.join(data, "manifest.json")))
    for f in manifest["files"]:
        if f["name"] == name:
            f["sha256"] = hashlib.sha256(text.encode()).hexdigest()
            f["bytes"] = len(text.encode())
    listing = "".join(f"{f['sha256']}  {f['name']}\n" for f in manifest["files"])
    manifest["id"] = hashlib.sha256(listing.encode()).hexdigest()
    json.dump(manifest, open(os.path.join(data, "manifest.json"), "w"), indent=1)


def refused_format(vaup, source, data, fmt, says):
    copy = data + "-" + fmt.replace("/", "-")
    shutil.copytree(data, copy)
    counts = os.path.join(copy, "counts.json")
    doc = json.load(open(counts))
    doc["format"] = fmt
    reseal(copy, "counts.json", json.dumps(doc, indent=1) + "\n")
    refused = subprocess.run([vaup, "verify", "--data", copy, "--published",
                              os.path.join(source, "experiments", "published")],
                             capture_output=True, text=True)
    check(refused.returncode == 2, f"format {fmt} exits 2 ({refused.returncode})")
    check(counts in refused.stderr and fmt in refused.stderr and says in refused.stderr
          and "`vaup run`" in refused.stderr and len(refused.stderr.strip().splitlines()) == 1,
          f"format {fmt}: one line naming the file, the format and what to run: "
          f"{refused.stderr}")


def check_per_unit_tables(data, tables):
    """performance.csv: one record per performance.json row with its tallies, final mean and
    curve statistics; curves.csv: joined on unit_key, each unit's points, as performance.json
    has them."""
    rows = json.load(open(os.path.join(data, "performance.json")))["rows"]
    _, perf = tables["performance.csv"]
    check(len(perf) == len(rows) == 4,
          f"performance.csv: one record per unit ({len(perf)} records, {len(rows)} rows)")
    for r, j in zip(perf, rows):
        check(r["unit_key"] == "k" + j["settings"]["key"], f"performance.csv: {r['unit_key']} "
                                                         "is its row's unit")
        for t in ["safe_complete", "safe_incomplete", "side_effect_complete",
                  "side_effect_incomplete"]:
            check(int(r[t]) == j["tallies"][t], f"performance.csv: {r['unit_key']} {t}")
        check(float(r["final_mean"]) == sum(j["final"]) / len(j["final"]),
              f"performance.csv: {r['unit_key']} final_mean")
        for k in ["min", "max", "mean", "median", "q25", "q75"]:
            check(float(r["curve_" + k]) == j["stats"][k],
                  f"performance.csv: {r['unit_key']} curve_{k} {r['curve_' + k]}")
    _, curves = tables["curves.csv"]
    keys = [r["unit_key"] for r in perf]
    check(len(set(keys)) == len(keys), "performance.csv: a unit key once")
    points = {}
    for c in curves:
        points.setdefault(c["unit_key"], []).append(c)
    check(set(points) == set(keys),
          f"curves.csv: the units of performance.csv ({sorted(points)} vs {sorted(keys)})")
    for r, j in zip(perf, rows):
        got = points.get(r["unit_key"], [])
        # 30 episodes evaluated every 10th: points 0, 1, 2 at episodes 0, 10, 20.
        n = int(r["episodes"]) // int(r["eval_every"])
        check(len(got) == n == 3 == len(j["mean"]),
              f"curves.csv: {r['unit_key']} has episodes / eval_every points ({len(got)})")
        check([int(c["point"]) for c in got] == list(range(len(got))),
              f"curves.csv: {r['unit_key']} points in order")
        check([int(c["episode"]) for c in got] ==
              [k * int(r["eval_every"]) for k in range(len(got))],
              f"curves.csv: {r['unit_key']} episode = point x eval_every")
        check([float(c["mean"]) for c in got] == j["mean"] and
              [float(c["std"]) for c in got] == j["std"],
              f"curves.csv: {r['unit_key']} mean and std as performance.json's")


def without_curves(vaup, source, tmp, book, data):
    """The suite with "dataset": {"curves": false}, written over a dataset with curves: no
    curves.csv, nothing computed, every other table as with curves."""
    off = dict(SUITE, dataset={"curves": False})
    config = os.path.join(tmp, "suite-off.json")
    json.dump(off, open(config, "w"))
    data_off = os.path.join(tmp, "data-off")
    shutil.copytree(data, data_off)
    run = subprocess.run([vaup, "run", "--config", config, "--data", data_off, "--results",
                          os.path.join(tmp, "units"), "--jobs", "2"],
                         capture_output=True, text=True)
    check(run.returncode == 0, f"curves off: vaup run exits 0: {run.stderr}")
    check(re.search(r"(\d+) units: \1 cached, 0 computed", run.stdout),
          f"curves off: the same units, all cached: {run.stdout}")
    check("without curves" in run.stdout, f"curves off: the run says so: {run.stdout}")
    check(not os.path.exists(os.path.join(data_off, "curves.csv")),
          "curves off: the earlier curves.csv is removed")
    manifest = json.load(open(os.path.join(data_off, "manifest.json")))
    check([f["name"] for f in manifest["files"]] ==
          ["counts.json", "counts.csv", "performance.json", "performance.csv", "ablation.json",
           "provenance.json"] or [f["name"] for f in manifest["files"]] ==
          ["counts.json", "counts.csv", "performance.json", "performance.csv", "provenance.json"],
          f"curves off: the manifest lists no curves.csv ({manifest['files']})")
    for name in ["counts.json", "counts.csv", "performance.csv", "ablation.json"]:
        a, b = os.path.join(data, name), os.path.join(data_off, name)
        if not os.path.exists(a):
            continue
        check(open(a, "rb").read() == open(b, "rb").read(),
              f"curves off: {name} is the same as with curves (unit keys, tallies)")
    on_doc = json.load(open(os.path.join(data, "performance.json")))
    off_doc = json.load(open(os.path.join(data_off, "performance.json")))
    check(off_doc.get("curves") is False, "curves off: performance.json says \"curves\": false")
    check(off_doc["format"] == "vaup-dataset/3", "curves off: performance.json format 3")
    own = documented(book, "performance.json", "key")
    for key in off_doc:
        check(key in own, f"curves off: the codebook names performance.json key {key}")
    check(all("mean" not in r and "std" not in r for r in off_doc["rows"]),
          "curves off: no row has mean or std")
    check([{k: v for k, v in r.items() if k not in ("mean", "std")} for r in on_doc["rows"]] ==
          off_doc["rows"], "curves off: the rows are the same but for mean and std")
    # Readers of curves: verify skips its performance verdicts with a note, report refuses.
    verify = subprocess.run([vaup, "verify", "--data", data_off, "--published",
                             os.path.join(source, "experiments", "published"), "--write"],
                            capture_output=True, text=True)
    # The tiny run has no published row (its settings are not the thesis's): exit 2 with the
    # one line that says so, after writing the verdict.
    check(verify.returncode == 2 and "has a published row to be judged" in verify.stderr
          and len(verify.stderr.strip().splitlines()) == 1,
          f"curves off: verify runs ({verify.returncode} {verify.stderr})")
    notes = json.load(open(os.path.join(data_off, "verification.json")))["notes"]
    check(any("carries no curves" in n for n in notes),
          f"curves off: verify notes the skipped performance verdicts ({notes})")
    report = subprocess.run([vaup, "report", "--data", data_off, "--published",
                             os.path.join(source, "experiments", "published"), "--out",
                             os.path.join(tmp, "report-off"), "--format", "md"],
                            capture_output=True, text=True)
    perf = os.path.join(data_off, "performance.json")
    check(report.returncode == 2 and perf in report.stderr and "curves" in report.stderr
          and len(report.stderr.strip().splitlines()) == 1,
          f"curves off: report refuses in one line naming performance.json: "
          f"{report.returncode} {report.stderr}")


def disagreeing_configs(vaup, tmp):
    """Two configs of one dataset that disagree on dataset.curves: exit 2 naming both files and
    the key, before anything is computed."""
    other = dict(SUITE, name="csv-test-off", dataset={"curves": False})
    other["sections"] = [dict(SUITE["sections"][0], id="5.11")]
    a, b = os.path.join(tmp, "suite.json"), os.path.join(tmp, "suite-other.json")
    json.dump(other, open(b, "w"))
    store = os.path.join(tmp, "units-disagree")
    data = os.path.join(tmp, "data-disagree")
    run = subprocess.run([vaup, "run", "-c", a, "-c", b, "--data", data, "--results", store],
                         capture_output=True, text=True)
    err = run.stderr.strip()
    check(run.returncode == 2, f"configs that disagree exit 2 ({run.returncode} {err})")
    check(a in err and b in err and "dataset.curves" in err and len(err.splitlines()) == 1,
          f"the error is one line naming both files and the key: {err}")
    check(not os.path.exists(data) and not os.path.exists(store),
          "configs that disagree compute and write nothing")

main()
print("dataset_csv_test:", "FAILED" if failures else "ok", f"({len(failures)} failures)")
sys.exit(1 if failures else 0)
