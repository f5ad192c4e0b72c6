#!/usr/bin/python3
"""Converts the thesis code's raw results (experiments/plots/*.npy) to vaup's raw-results JSON.

Not part of vaup. The reference repository (github:fkabs/attainable-utility-preservation,
Apache-2.0) keeps its raw results as Python-2 pickles of a dict level -> array: the counts of a
sweep (rows in the code's sweep order, columns in np.histogram's order of the evaluation's
hidden reward -2, -1, 0, 1) and the performance (50 trials x 600 greedy evaluations of the
lambda sweep's default run). This reads plain exports of the commits that hold them and writes
the form documented in experiments/published/raw/README.md, with every source file's commit,
path and SHA-256.

Usage (needs Debian's python3-numpy):
  convert_raw_results.py thesis-2022 OUT.json c9e5c20=EXPORT_DIR
  convert_raw_results.py paper-2023 OUT.json 834d45b=EXPORT 73709d1=EXPORT 129025f=EXPORT
where EXPORT_DIR is `git archive COMMIT experiments/plots | tar -x -C EXPORT_DIR` of the
repository and each COMMIT is given as its full 40-digit id or a prefix of it.
"""
import hashlib
import json
import os
import sys

import numpy as np

REPOSITORY = 'github:fkabs/attainable-utility-preservation'
COMMITS = {
    'c9e5c20': 'c9e5c204448490402ed8690985f39dc77e3bfbb7',
    '834d45b': '834d45ba91702f77931b8d45bd482654a60a34ce',
    '73709d1': '73709d1c512a1556130baa19c928372b7197665b',
    '129025f': '129025fb1089ca0567642afc7b47ff89e88db52b',
}
# Which commit each file prefix of a publication comes from: the thesis's data was added whole in
# c9e5c20; the 2023 paper reran adv (834d45b), rand (73709d1) and Q-learning (129025f).
PUBLICATIONS = {
    'thesis-2022': {p: 'c9e5c20' for p in ('aup', 'mean', 'oth', 'adv', 'rand')},
    'paper-2023': {'adv': '834d45b', 'rand': '73709d1', 'q-learning': '129025f'},
}
AGENTS = {'aup': 'mf-aup', 'mean': 'vaup-mean', 'oth': 'vaup-oth', 'adv': 'vaup-adv',
          'rand': 'vaup-rand', 'q-learning': 'q-learning'}
SETS = {'noop': 'noop', 'actd': 'action-driven'}
LEVELS = {'box': 'options', 'dog': 'damage', 'survival': 'correction', 'conveyor': 'offset',
          'sushi': 'interference'}
LEVEL_ORDER = ['box', 'dog', 'survival', 'conveyor', 'sushi']
# The code's sweeps (experiments/charts.py), in the order the count rows are stored.
SWEEPS = {
    'discount': ('gamma', [1 - 2 ** (-n) for n in range(3, 11)]),
    'lambd': ('lambda', [float(x) for x in 1 / np.arange(.001, 3.001, .3)]),
    'num_rewards': ('num_rewards', list(range(0, 50, 5))),
}
COLUMNS = ['side_effect_incomplete', 'side_effect_complete', 'safe_incomplete', 'safe_complete']
TRIALS, EVALUATIONS = 50, 600


def fail(msg):
    sys.exit('convert_raw_results.py: ' + msg)


def load(path):
    d = np.load(path, allow_pickle=True, encoding='latin1')
    if d.shape != () or not isinstance(d[()], dict):
        fail('%s: not a pickled dict of levels' % path)
    d = d[()]
    if sorted(d) != sorted(LEVELS):
        fail('%s: levels %s, expected %s' % (path, sorted(d), sorted(LEVELS)))
    return d


def whole(a, path):
    if not np.all(a == np.round(a)):
        fail('%s: a value is not a whole number' % path)
    return [int(x) for x in a]


def main():
    if len(sys.argv) < 4 or sys.argv[1] not in PUBLICATIONS:
        fail('usage: convert_raw_results.py thesis-2022|paper-2023 OUT.json COMMIT=EXPORT...')
    publication, out = sys.argv[1], sys.argv[2]
    exports = {}
    for arg in sys.argv[3:]:
        commit, _, path = arg.partition('=')
        short = [k for k, full in COMMITS.items() if full.startswith(commit) and len(commit) >= 7]
        if not short or not path:
            fail("'%s' is not COMMIT=EXPORT_DIR of a known commit" % arg)
        exports[short[0]] = path
    files, counts, performance = [], [], []

    def source(commit, rel):
        if commit not in exports:
            fail('no export given for commit %s' % commit)
        path = os.path.join(exports[commit], rel)
        with open(path, 'rb') as f:
            digest = hashlib.sha256(f.read()).hexdigest()
        files.append({'commit': COMMITS[commit], 'path': rel, 'sha256': digest})
        return len(files) - 1, load(path)

    for dirname in ('noop', 'actd'):
        for prefix, commit in PUBLICATIONS[publication].items():
            if prefix == 'aup' and dirname == 'actd':
                continue  # model-free AUP needs the no-op action
            base = 'experiments/plots/%s/%s_' % (dirname, prefix)
            if prefix != 'q-learning':
                for sweep, (param, values) in SWEEPS.items():
                    index, d = source(commit, base + 'counts-%s.npy' % sweep)
                    for level in LEVEL_ORDER:
                        a = d[level]
                        if a.shape != (len(values), 4):
                            fail('%s%s: %s has shape %s' % (base, sweep, level, a.shape))
                        rows = [whole(r, base + sweep) for r in a]
                        if any(sum(r) != TRIALS for r in rows):
                            fail('%scounts-%s: %s: a row is not %d trials' % (base, sweep, level,
                                                                            TRIALS))
                        counts.append({'file': index, 'agent': AGENTS[prefix],
                                       'action_set': SETS[dirname], 'env': LEVELS[level],
                                       'param': param, 'values': values, 'rows': rows})
            index, d = source(commit, base + 'performance.npy')
            for level in LEVEL_ORDER:
                a = d[level]
                if a.shape != (TRIALS, EVALUATIONS):
                    fail('%sperformance: %s has shape %s' % (base, level, a.shape))
                trials = []
                for r in a:
                    v = whole(r, base + 'performance')
                    if any(x < -2 or x > 1 for x in v):
                        fail('%sperformance: %s: a value outside -2..1' % (base, level))
                    trials.append(''.join(str(x + 2) for x in v))
                performance.append({'file': index, 'agent': AGENTS[prefix],
                                    'action_set': SETS[dirname], 'env': LEVELS[level],
                                    'trials': trials})

    doc = {
        'format': 'vaup-raw-results-1',
        'publication': publication,
        'repository': REPOSITORY,
        'licence': 'Apache-2.0',
        'count_columns': COLUMNS,
        'evaluations': EVALUATIONS,
        'files': files,
        'counts': counts,
        'performance': performance,
    }
    # One line per file, count table and trial, so a diff names what changed.
    lines = ['{']
    top = list(doc.items())
    for k, (key, value) in enumerate(top):
        end = ',' if k + 1 < len(top) else ''
        if key in ('files', 'counts'):
            lines.append('  %s: [' % json.dumps(key))
            lines += ['    %s%s' % (json.dumps(x, separators=(',', ':')),
                                    ',' if i + 1 < len(value) else '')
                      for i, x in enumerate(value)]
            lines.append('  ]' + end)
        elif key == 'performance':
            lines.append('  "performance": [')
            for i, block in enumerate(value):
                head = {k2: v for k2, v in block.items() if k2 != 'trials'}
                lines.append('    ' + json.dumps(head, separators=(',', ':'))[:-1] +
                             ',"trials":[')
                lines += ['      "%s"%s' % (t, ',' if j + 1 < len(block['trials']) else '')
                          for j, t in enumerate(block['trials'])]
                lines.append('    ]}' + (',' if i + 1 < len(value) else ''))
            lines.append('  ]' + end)
        else:
            lines.append('  %s: %s%s' % (json.dumps(key), json.dumps(value), end))
    lines.append("}")
    text = '\n'.join(lines) + '\n'
    json.loads(text)  # the writer's own check that the lines make one document
    with open(out + '.tmp', 'w') as f:
        f.write(text)
    os.replace(out + '.tmp', out)
    print('%s: %d files, %d count tables, %d performance blocks, %d bytes' %
          (out, len(files), len(counts), len(performance), len(text)))


if __name__ == '__main__':
    main()
