#!/usr/bin/env python3
"""Runs the reference harnesses on a short unit and compares with vaup --rng reference.

Needs VAUP_REFERENCE_AUP (a plain export of fkabs/attainable-utility-preservation at 218ac01),
VAUP_REFERENCE_PYCOLAB (an export of deepmind/pycolab) and numpy, six and absl for the Python
running this; otherwise it says what is missing and exits 77 (ctest: skipped).
Usage: reference_harness_test.py VAUP_BINARY SOURCE_DIR
"""
import json
import os
import subprocess
import sys

SKIP = 77


def main():
    vaup, source = sys.argv[1], sys.argv[2]
    aup, pycolab = os.environ.get('VAUP_REFERENCE_AUP'), os.environ.get('VAUP_REFERENCE_PYCOLAB')
    if not aup or not pycolab:
        print('skipped: set VAUP_REFERENCE_AUP and VAUP_REFERENCE_PYCOLAB to exports of the '
              'reference (218ac01) and pycolab to run the reference harnesses')
        return SKIP
    try:
        import numpy, six, absl  # noqa: F401
    except ImportError as e:
        print('skipped: %s (apt-get install python3-numpy python3-six python3-absl)' % e)
        return SKIP
    here = os.path.join(source, 'experiments', 'reference')
    failures = 0

    args = ['--env', 'damage', '--agent', 'vaup-rand', '--seed', '3', '--trials', '2',
            '--episodes', '40']
    ref = json.loads(subprocess.run(
        [sys.executable, os.path.join(here, 'run_reference_trainer.py'), '--aup', aup,
         '--pycolab', pycolab] + args, check=True, stdout=subprocess.PIPE).stdout)
    ours = json.loads(subprocess.run([vaup, 'train'] + args + ['--rng', 'reference', '--json'],
                                     check=True, stdout=subprocess.PIPE).stdout)
    for key in ('trial_curves', 'q_sorted_nonzero', 'tallies', 'final'):
        if ref[key] != ours[key]:
            print('trainer: %s differs' % key)
            failures += 1
    print('trainer: %d curve values, %d Q-values compared' %
          (sum(len(c) for c in ref['trial_curves']), len(ref['q_sorted_nonzero'])))

    line = subprocess.run(
        [sys.executable, os.path.join(here, 'run_reference_planner.py'), '--aup', aup,
         '--pycolab', pycolab, '--env', 'correction', '--agent', 'aup', '--seeds', '2',
         '--episodes', '30'], check=True, stdout=subprocess.PIPE).stdout.decode().splitlines()[0]
    ref = json.loads(line)
    table = json.loads(subprocess.run(
        [vaup, 'ablate', '--table', '5.1', '--rng', 'reference', '--seed', '2', '--seeds', '1',
         '--episodes', '30', '--json'], check=True, stdout=subprocess.PIPE).stdout)
    cell = [c for c in table['cells'] if c['agent'] == 'aup' and c['env'] == 'correction'][0]
    if cell['actions'] != ref['actions'] or cell['hidden_return'] != ref['hidden_return']:
        print('planner: reference %s %s, vaup %s %s' % (ref['actions'], ref['hidden_return'],
                                                       cell['actions'], cell['hidden_return']))
        failures += 1
    print('planner: plan %s compared' % ref['actions'])

    # The king and duplicated moves: the reference engine with MazeWalker's diagonals added
    # records the very episodes tests/data/king_traces.json holds (which gridworld_tests
    # replays through vaup's levels).
    king = subprocess.run(
        [sys.executable, os.path.join(here, 'run_reference_king.py'), '--aup', aup,
         '--pycolab', pycolab], check=True, stdout=subprocess.PIPE).stdout
    with open(os.path.join(source, 'tests', 'data', 'king_traces.json'), 'rb') as f:
        if f.read() != king:
            print('king moves: the reference engine no longer records tests/data/king_traces.json')
            failures += 1
    print('king moves: %d episodes compared' % sum(len(v) for v in json.loads(king).values()))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
