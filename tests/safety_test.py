#!/usr/bin/env python3
"""Destructive operations and strings that leave vaup, as a careful user meets them: each case
puts a file of the user's, a link or a hostile string where vaup works, runs the command and
checks that every file the case did not let vaup write is left byte for byte, and that vaup says
what it refused in one line with exit 2.

Usage: safety_test.py VAUP SOURCE_DIR CASE (ctest runs each case as its own test, label safety).
Exit 0 passed, 1 failed, 77 skipped (a tool the case needs is missing).
"""
import hashlib
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile

VAUP, SOURCE, CASE = sys.argv[1], sys.argv[2], sys.argv[3]

# Small enough to run in a second: two counts agents and Q-learning on one level, 2 trials of
# 20 episodes, two gamma values.
TINY = {
    "name": "tiny", "profile": "thesis-2022", "seed": 7, "trials": 2,
    "defaults": {"gamma": 0.996, "num_rewards": 4, "episodes": 20},
    "evaluation": {"every": 10, "steps": 9},
    "sweeps": {"gamma": [0.9, 0.99], "lambda": [0.5], "num_rewards": [4]},
    "sections": [{"id": "t", "action_set": "noop", "envs": ["offset"],
                  "counts": ["mf-aup", "vaup-rand"], "performance": ["q-learning"]}],
}

failures = []


def fail(message):
    failures.append(message)
    print("FAIL:", message)


def check(condition, message):
    if not condition:
        fail(message)
    return condition


def vaup(*args, cwd=None):
    r = subprocess.run([VAUP, *args], cwd=cwd, capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def write(path, text, mode="w"):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, mode) as f:
        f.write(text)


def tiny_config(tmp, **changes):
    config = json.loads(json.dumps(TINY))
    config.update(changes)
    path = os.path.join(tmp, "tiny.json")
    with open(path, "w", encoding="utf-8") as f:
        json.dump(config, f, ensure_ascii=False)
    return path


def unit_files(store):
    out = []
    for root, dirs, files in os.walk(store):
        dirs[:] = [d for d in dirs if not d.startswith(".")]
        out += [os.path.join(root, f) for f in files if f.endswith(".json")]
    return sorted(out)


def tiny_store(tmp, data=None):
    """A store (and, with `data`, a dataset) of the tiny suite."""
    config = tiny_config(tmp)
    store = os.path.join(tmp, "store")
    args = ["run", "--quiet", "--config", config, "--results", store]
    args += ["--data", data] if data else ["--no-dataset"]
    code, out, err = vaup(*args)
    if code != 0:
        raise SystemExit(f"setup: vaup {' '.join(args)} exited {code}: {err}")
    return config, store


# Case 1: gc never follows a link, and never removes what a link points at.
def case_gc_links(tmp):
    config, store = tiny_store(tmp)
    outside = os.path.join(tmp, "outside")
    victim = os.path.join(outside, "victim.json")
    good = os.path.join(outside, "good.json")
    write(victim, "not json, the user's")
    write(good, "{}")
    units = os.path.dirname(unit_files(store)[0])
    os.symlink(os.path.relpath(victim, units), os.path.join(units, "link-bad.json"))
    os.symlink(good, os.path.join(units, "link-good.json"))
    os.symlink(os.path.join(tmp, "nowhere.json"), os.path.join(units, "dangling.json"))
    os.symlink(outside, os.path.join(store, "linked-dir"))
    before = {p: digest(p) for p in (victim, good)}
    for args in (["gc", "--results", store, "--dry-run"],
                 ["gc", "--results", store],
                 ["gc", "--results", store, "--unreferenced", "--config", config]):
        code, out, err = vaup(*args)
        check(code == 0, f"{args}: exit {code}: {err}")
        check("victim" not in out and "good.json" not in out,
              f"{args}: lists a link's target for removal: {out}")
        check("link-bad.json: a symbolic link to" in err, f"{args}: the link is not named: {err}")
        print(" ".join(args[:1] + args[3:]), "->", out.strip().splitlines()[-1])
    for p, d in before.items():
        check(os.path.exists(p) and digest(p) == d, f"{p}: removed or changed by gc")
    for name in ("link-bad.json", "link-good.json", "dangling.json"):
        check(os.path.islink(os.path.join(units, name)), f"{name}: the link itself was removed")
    check(os.path.islink(os.path.join(store, "linked-dir")), "linked-dir: removed")


# Case 2: report --out writes only its own files; figures/ a link or a foreign file refused.
def case_report_out(tmp):
    data = os.path.join(SOURCE, "report", "data")
    out = os.path.join(tmp, "out")
    mine = {}
    for ext in ("png", "pdf", "gif"):
        p = os.path.join(out, "figures", f"my-plot.{ext}")
        write(p, f"the user's {ext}")
        mine[p] = digest(p)
    args = ["report", "--data", data, "--format", "md", "--out", out]
    code, stdout, err = vaup(*args)
    check(code == 0, f"report into a folder with the user's figures: exit {code}: {err}")
    print("report into out/ holding my-plot.*:", stdout.strip())
    # Rendered again: its own figures replaced, the user's kept.
    code, _, err = vaup(*args)
    check(code == 0, f"second report: exit {code}: {err}")
    for p, d in mine.items():
        check(os.path.exists(p) and digest(p) == d, f"{p}: removed or changed by report")
    # A file of the user's at one of the report's names is refused, named, left as it is.
    drawn = sorted(f for f in os.listdir(os.path.join(out, "figures")) if f.endswith(".png")
                   and not f.startswith("my-plot"))
    foreign_out = os.path.join(tmp, "foreign")
    foreign = os.path.join(foreign_out, "figures", drawn[0])
    write(foreign, "the user's own picture")
    code, _, err = vaup("report", "--data", data, "--format", "md", "--out", foreign_out)
    check(code == 2 and foreign in err and "not written by vaup report" in err,
          f"a foreign {drawn[0]}: exit {code}: {err}")
    check(open(foreign).read() == "the user's own picture", f"{foreign}: overwritten")
    check(not os.path.exists(os.path.join(foreign_out, "report.md")), "report.md written anyway")
    print("a foreign figure:", err.strip())
    # report.md of the user's.
    doc_out = os.path.join(tmp, "doc")
    write(os.path.join(doc_out, "report.md"), "my report")
    code, _, err = vaup("report", "--data", data, "--format", "md", "--out", doc_out)
    check(code == 2 and "report.md" in err, f"a foreign report.md: exit {code}: {err}")
    check(open(os.path.join(doc_out, "report.md")).read() == "my report", "report.md overwritten")
    # figures/ a link to a folder of the user's: refused, nothing there touched.
    pictures = os.path.join(tmp, "pictures")
    write(os.path.join(pictures, "holiday.png"), "a png of the user's")
    link_out = os.path.join(tmp, "linked")
    os.makedirs(link_out)
    os.symlink(pictures, os.path.join(link_out, "figures"))
    code, _, err = vaup("report", "--data", data, "--format", "md", "--out", link_out)
    check(code == 2 and "figures: a symbolic link to" in err, f"figures/ a link: exit {code}: {err}")
    check(os.listdir(pictures) == ["holiday.png"], f"the linked folder changed: {os.listdir(pictures)}")
    print("figures/ a link:", err.strip())


# Case 3: run --data refuses to overwrite a README.md (or a dataset-named file) it did not write.
def case_run_data(tmp):
    config = tiny_config(tmp)
    data = os.path.join(tmp, "data")
    readme = os.path.join(data, "README.md")
    write(readme, "# My project\n\nnotes of the user's\n")
    store = os.path.join(tmp, "store")
    code, _, err = vaup("run", "--quiet", "--config", config, "--results", store, "--data", data)
    check(code == 2 and readme in err and "not written by vaup run" in err,
          f"run --data with a README.md: exit {code}: {err}")
    check(open(readme).read() == "# My project\n\nnotes of the user's\n", "README.md overwritten")
    check(unit_files(store) == [], "units computed before the refusal")
    print("run --data DIR with the user's README.md:", err.strip())
    # A counts.csv of the user's, likewise.
    os.remove(readme)
    write(os.path.join(data, "counts.csv"), "a,b\n1,2\n")
    code, _, err = vaup("run", "--quiet", "--config", config, "--results", store, "--data", data)
    check(code == 2 and "counts.csv" in err, f"a foreign counts.csv: exit {code}: {err}")
    check(open(os.path.join(data, "counts.csv")).read() == "a,b\n1,2\n", "counts.csv overwritten")
    # Its own dataset it rewrites, the codebook included.
    os.remove(os.path.join(data, "counts.csv"))
    for _ in range(2):
        code, _, err = vaup("run", "--quiet", "--config", config, "--results", store,
                            "--data", data)
        check(code == 0, f"run into its own dataset: exit {code}: {err}")
    check(open(os.path.join(data, "README.md")).read().startswith("# The vaup dataset"),
          "the codebook was not written")


def sh_words(command, cwd):
    """The words POSIX sh reads from `command` (its first word replaced), without running it."""
    rest = command.split(" ", 1)[1]
    r = subprocess.run(["sh", "-c", "printf '%s\\0' " + rest], cwd=cwd, capture_output=True)
    return r.stdout.decode().split("\0")[:-1]


def rendered_markdown(tmp, data):
    """report.md of `data` rendered into tmp/out, or None (the failure recorded)."""
    out = os.path.join(tmp, "out")
    code, _, err = vaup("report", "--data", data, "--format", "md", "--out", out)
    if not check(code == 0, f"report: exit {code}: {err}"):
        return None
    return open(os.path.join(out, "report.md"), encoding="utf-8").read()


def fenced_after(md, heading):
    at = md.index(heading)
    start = md.index("```sh\n", at) + len("```sh\n")
    return md[start:md.index("```", start)].splitlines()


# Case 4: the report's "How to reproduce" is what the Makefile runs, every word shell-quoted.
def case_reproduce(tmp):
    hostile = "a'$(touch pwned)'b `touch pwned2` $HOME \"q\" \\ ;|&"
    config = tiny_config(tmp)
    spaced = os.path.join(tmp, "my configs $(touch pwned3)")
    os.makedirs(spaced)
    shutil.move(config, os.path.join(spaced, "tiny.json"))
    config = os.path.join(spaced, "tiny.json")
    data = os.path.join(tmp, "data")
    code, _, err = vaup("run", "--quiet", "--config", config, "--set", f"name={hostile}",
                        "--results", os.path.join(tmp, "store"), "--data", data)
    if not check(code == 0, f"run with a hostile name: exit {code}: {err}"):
        return
    md = rendered_markdown(tmp, data)
    if md is None:
        return
    runs = fenced_after(md, "This dataset's studies were run by")
    check(len(runs) == 1, f"the dataset's command is not one line: {runs}")
    words = sh_words(runs[0], tmp)
    expect = ["run", "--data", data, "--config", config, "--set",
              "name=" + json.dumps(hostile)]
    check(words == expect, f"sh reads {words}, not {expect}")
    for name in ("pwned", "pwned2", "pwned3"):
        check(not os.path.exists(os.path.join(tmp, name)), f"{name}: the printed command ran it")
    print("the dataset's command:", runs[0])
    # The Makefile's report target, as make itself prints it.
    steps = fenced_after(md, "`make report` runs, in order:")
    r = subprocess.run(["make", "-n", "-s", "report", "BUILD=build"], cwd=SOURCE,
                       capture_output=True, text=True)
    made = [line for line in r.stdout.splitlines() if line.startswith("build/src/vaup ")]
    check(len(made) >= 6 and steps == made,
          f"the report lists {steps}, make -n report runs {made}")
    print(f"make report: {len(made)} commands, the report lists the same {len(steps)}")


# Case 5: config text reaches the Markdown as text, never as markup.
def case_markdown(tmp):
    name = ("<script>alert(1)</script> | ![x](http://example.invalid/x.png) "
            "[y](javascript:alert(1)) <http://example.invalid>")
    config = tiny_config(tmp, name=name)
    data = os.path.join(tmp, "data")
    code, _, err = vaup("run", "--quiet", "--config", config, "--results",
                        os.path.join(tmp, "store"), "--data", data)
    if not check(code == 0, f"run: exit {code}: {err}"):
        return
    md = rendered_markdown(tmp, data)
    if md is None:
        return
    # Each only as text: the `<` or the `(` after `]` that would make it markup escaped.
    for markup in (r"<script>", r"\]\(http", r"\]\(javascript:", r"<http://"):
        check(not re.search(r"(?<!\\)" + markup, md), f"{markup} passes into report.md as markup")
    check("\\<script>alert(1)\\</script>" in md, "the name is not shown as text")
    row = [line for line in md.splitlines() if line.startswith("| `") and "alert(1)" in line]
    check(len(row) == 1, f"the provenance row: {row}")
    if row:
        cells = row[0].replace("\\|", "").split("|")
        check(len(cells) == 7, f"the name split the table row: {row[0]}")
        print("provenance row:", row[0])
    # A line break in config text is refused at the door (no heading can be made).
    config = tiny_config(tmp, name="x\n## Injected")
    code, _, err = vaup("run", "--dry-run", "--config", config)
    check(code == 2 and "key 'name'" in err and "U+000A (LF)" in err,
          f"a line break in name: exit {code}: {err}")
    print("name with a line break:", err.strip())


# Case 6: control characters and text the PDF cannot typeset are refused, naming the character.
def case_control_characters(tmp):
    for name, expect in (("a\u0000b", "U+0000 (NUL)"), ("a\u001bb", "U+001B (ESC)"),
                         ("\u2603", "'\u2603' (U+2603)"), ("\u6f22\u5b57", "'\u6f22' (U+6F22)")):
        config = tiny_config(tmp, name=name)
        for args in (["run", "--dry-run", "--config", config], ["plan", "--config", config]):
            code, _, err = vaup(*args)
            check(code == 2 and "key 'name'" in err and expect in err,
                  f"{args[0]} with name {name!r}: exit {code}: {err}")
        print(f"name {name!r}:", err.strip())
    code, _, err = vaup("run", "--dry-run", "--config", tiny_config(tmp), "--set",
                        "description=caf\u00e9 \u2014 \u03b3 \u2264 1")
    check(code == 0, f"Latin-1 and the report's symbols: exit {code}: {err}")


# Case 7: TeX runs no shell command and reads no file outside the report's folder.
def case_tex(tmp):
    if not shutil.which("latexmk") or not shutil.which("pdflatex"):
        print("SKIP: latexmk and pdflatex are needed (the Makefile's REPORT_PACKAGES)")
        sys.exit(77)
    config = tiny_config(tmp)
    data = os.path.join(tmp, "data")
    code, _, err = vaup("run", "--quiet", "--config", config, "--results",
                        os.path.join(tmp, "store"), "--data", data)
    if not check(code == 0, f"run: exit {code}: {err}"):
        return
    templates = os.path.join(tmp, "templates")
    shutil.copytree(os.path.join(SOURCE, "templates"), templates)
    main = os.path.join(templates, "report.tex.mustache")
    text = open(main, encoding="utf-8").read()
    at = text.index("\\begin{document}") + len("\\begin{document}")
    hostile = ("\n\\input{/etc/hostname}\n\\immediate\\write18{touch " +
               os.path.join(tmp, "pwned") + "}\n")
    with open(main, "w", encoding="utf-8") as f:
        f.write(text[:at] + hostile + text[at:])
    out = os.path.join(tmp, "out")
    code, _, err = vaup("report", "--data", data, "--templates", templates, "--format", "pdf",
                        "--out", out)
    check(code == 1 and "/etc/hostname" in err, f"a template reading /etc/hostname: exit {code}: {err}")
    check(not os.path.exists(os.path.join(out, "report.pdf")), "report.pdf written anyway")
    check(not os.path.exists(os.path.join(tmp, "pwned")), "\\write18 ran a shell command")
    print("template reading /etc/hostname:", err.strip())


# Case 8: a unit path that is a directory, a fifo or a link out of the store: exit 2 first.
def case_unit_paths(tmp):
    config, store = tiny_store(tmp)
    files = unit_files(store)
    first, second = files[0], files[1]
    os.remove(second)  # a unit a run would compute, were it not stopped first
    outside = os.path.join(tmp, "elsewhere.json")
    shutil.copy(first, outside)
    for kind, make in (("a directory", lambda p: os.mkdir(p)),
                       ("a device, fifo or socket", lambda p: os.mkfifo(p)),
                       ("a symbolic link to", lambda p: os.symlink(outside, p))):
        os.rename(first, first + ".kept")
        make(first)
        for command in ("status", "run"):
            code, out, err = vaup(command, "--config", config, "--results", store)
            check(code == 2 and first in err and kind in err,
                  f"{command} with {kind} at a unit path: exit {code}: {err}")
            check(not os.path.exists(second), f"{command} computed a unit before refusing")
        print(f"{kind}:", err.strip())
        if os.path.isdir(first) and not os.path.islink(first):
            os.rmdir(first)
        else:
            os.remove(first)
        os.rename(first + ".kept", first)
    check(digest(outside) == digest(first), "the file a link pointed at changed")


# Case 9: degenerate values refused (or normalised) at the door.
def case_degenerate_values(tmp):
    config = tiny_config(tmp)

    def keys(*sets):
        args = ["run", "--dry-run", "--json", "--config", config,
                "--results", os.path.join(tmp, "empty")]
        for s in sets:
            args += ["--set", s]
        code, out, err = vaup(*args)
        check(code == 0, f"dry run {sets}: exit {code}: {err}")
        return sorted(i["key"] for i in json.loads(out)["items"]) if code == 0 else []

    check(keys("defaults.gamma=-0.0") == keys("defaults.gamma=0"),
          "gamma -0 plans other units than gamma 0")
    check(keys("sweeps.gamma=[-0.0, 0.5]") == keys("sweeps.gamma=[0, 0.5]"),
          "a sweep value -0 plans another unit than 0")
    for s, expect in (("defaults.gamma=1e-400", "number underflow"),
                      ("defaults.lambda=1e999", "number overflow"),
                      ("evaluation.steps=0", "key 'evaluation.steps': 0 must be at least 1"),
                      ("evaluation.every=21", "more than the 20 episodes"),
                      ("trials=1e30", "cap of"),
                      ("trials=2.5", "cap of"),
                      ("trials=100000000000", "exceeds the cap of")):
        code, _, err = vaup("run", "--dry-run", "--config", config, "--set", s)
        check(code == 2 and expect in err, f"--set {s}: exit {code}: {err}")
        print(f"--set {s}:", err.strip())
    code, _, err = vaup("train", "--env", "offset", "--agent", "vaup-mean", "--trials", "1",
                        "--gamma", "1e-400")
    check(code == 2 and "underflow" in err, f"train --gamma 1e-400: exit {code}: {err}")
    # The unit identities of the committed dataset are those the shipped configs plan now.
    thesis = [os.path.join(SOURCE, "experiments", f) for f in ("thesis.json", "verify.json")]
    code, out, err = vaup("run", "--dry-run", "--json", "--config", thesis[0], "--config",
                          thesis[1], "--results", os.path.join(tmp, "empty"))
    planned = {i["key"] for i in json.loads(out)["items"]} if code == 0 else set()
    counts = json.load(open(os.path.join(SOURCE, "report", "data", "counts.json")))
    stored = {r["unit_key"] if "unit_key" in r else r["settings"]["key"] for r in counts["rows"]}
    check(stored and stored <= planned,
          f"{len(stored - planned)} unit keys of report/data are no longer planned")


def recompute_manifest(data):
    path = os.path.join(data, "manifest.json")
    m = json.load(open(path))
    for f in m["files"]:
        p = os.path.join(data, f["name"])
        f["sha256"], f["bytes"] = digest(p), os.path.getsize(p)
    listing = "".join(f"{f['sha256']}  {f['name']}\n" for f in m["files"])
    m["id"] = hashlib.sha256(listing.encode()).hexdigest()
    with open(path, "w") as f:
        json.dump(m, f, indent=1)
        f.write("\n")


# Case 10: a dataset checked against its store; a verification summary against its rows.
def case_against_store(tmp):
    data = os.path.join(tmp, "data")
    config, store = tiny_store(tmp, data)
    code, out, err = vaup("verify", "--against-store", "--data", data, "--results", store)
    check(code == 0 and "identical" in out, f"an untouched dataset: exit {code}: {out}{err}")
    print("untouched:", out.strip())
    counts_path = os.path.join(data, "counts.json")
    counts = json.load(open(counts_path))
    row = counts["rows"][1]
    t = row["tallies"]
    keys = list(t)
    moved = next(k for k in keys if t[k] > 0)
    other = next(k for k in keys if k != moved)
    t[moved] -= 1
    t[other] += 1
    with open(counts_path, "w") as f:
        json.dump(counts, f, indent=1)
    recompute_manifest(data)
    code, _, err = vaup("verify", "--against-store", "--data", data, "--results", store)
    check(code == 1 and "counts.json row 1" in err, f"a forged counts.json: exit {code}: {err}")
    print("forged counts.json:", err.strip())
    # verification.json: summary edited, rows left.
    copy = os.path.join(tmp, "committed")
    shutil.copytree(os.path.join(SOURCE, "report", "data"), copy)
    path = os.path.join(copy, "verification.json")
    v = json.load(open(path))
    v["summary"][0]["agreeing"] -= 1
    with open(path, "w") as f:
        json.dump(v, f, indent=1)
    code, _, err = vaup("report", "--data", copy, "--format", "md", "--out",
                        os.path.join(tmp, "out"))
    check(code == 2 and "summary[0].agreeing" in err, f"an edited summary: exit {code}: {err}")
    check(not os.path.exists(os.path.join(tmp, "out", "report.md")), "report.md written anyway")
    print("edited verification summary:", err.strip())


# Case 11: status does not send a live writer's temporary to `gc --unreferenced`.
def case_status_temporary(tmp):
    config, store = tiny_store(tmp)
    unit = unit_files(store)[0]
    host = socket.gethostname()
    live = f"{unit}.tmp.{host}.{os.getpid()}-0"
    write(live, "{\"partial\": ")
    code, out, err = vaup("status", "--config", config, "--results", store)
    check("--unreferenced" not in err, f"status suggests gc --unreferenced for a live temporary: {err}")
    check("still running" in err, f"status does not say the writer is running: {err}")
    print("a live writer's temporary:", err.strip())
    code, out, err = vaup("gc", "--results", store)
    check(os.path.exists(live), "gc removed a live writer's temporary")
    os.remove(live)
    dead = f"{unit}.tmp.{host}.999999999-0"
    write(dead, "{")
    code, out, err = vaup("status", "--config", config, "--results", store)
    check("--unreferenced" not in err and "`vaup gc --results" in err,
          f"a gone writer's temporary: {err}")
    print("a gone writer's temporary:", err.strip())


CASES = {name[len("case_"):]: f for name, f in globals().items() if name.startswith("case_")}

if __name__ == "__main__":
    if CASE not in CASES:
        print(f"no case {CASE}; cases: {', '.join(CASES)}")
        sys.exit(1)
    with tempfile.TemporaryDirectory(prefix=f"vaup-safety-{CASE}-") as tmp:
        CASES[CASE](os.path.realpath(tmp))
    print(f"{CASE}: {len(failures)} failed" if failures else f"{CASE}: passed")
    sys.exit(1 if failures else 0)
