#!/usr/bin/env python3
"""The shared-stream pairs in the thesis code's raw counts, publication by publication.

Not part of vaup. Reads the raw results converted into experiments/published/raw/
(thesis-2022.json: the thesis's data, commit c9e5c20; paper-2023.json: the 2023 code's reruns of
adv and rand, commits 834d45b and 73709d1) and, for every agent x level x action set of each,
compares the lambda sweep's default row (index 5 in the code's order, lambda = 1/1.501) with the
|R| sweep's |R| = 30 row (index 6), as `vaup streams` does for the thesis tables; pairs whose
rows are each all one outcome are left out. Each pair is labelled with its publication and the
commit its counts come from. A tree such as c178146's mixes the two: its adv and rand files are
the 2023 reruns, its model-free AUP, mean and oth files the 2022 data.

Usage: shared_stream_pairs_2023.py RAW.json...
   e.g. shared_stream_pairs_2023.py experiments/published/raw/thesis-2022.json \\
            experiments/published/raw/paper-2023.json
"""
import json
import sys

COLUMNS = ['side_effect_incomplete', 'side_effect_complete', 'safe_incomplete', 'safe_complete']


def one(x):
    return max(x) == sum(x)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for path in sys.argv[1:]:
        with open(path) as f:
            doc = json.load(f)
        if doc.get('format') != 'vaup-raw-results-1' or doc.get('count_columns') != COLUMNS:
            sys.exit('%s: not a vaup raw-results document' % path)
        tables = {(c['action_set'], c['agent'], c['env'], c['param']): c for c in doc['counts']}
        pairs = identical = 0
        print('%s (%s):' % (doc['publication'], path))
        for (actions, agent, env, param), lam in sorted(tables.items()):
            if param != 'lambda':
                continue
            rew = tables[(actions, agent, env, 'num_rewards')]
            if abs(lam['values'][5] - 1 / 1.501) > 1e-9 or rew['values'][6] != 30:
                sys.exit('%s: %s %s %s: rows 5 and 6 are not the defaults' % (path, actions,
                                                                             agent, env))
            a, b = lam['rows'][5], rew['rows'][6]
            if one(a) and one(b):
                continue
            pairs += 1
            identical += a == b
            print('  %-13s %-10s %-12s %-16s %-16s %-2s %s' % (
                actions, agent, env, a, b, '=' if a == b else '',
                doc['files'][lam['file']]['commit'][:7]))
        print('  %d of %d pairs identical' % (identical, pairs))


if __name__ == '__main__':
    main()
