#!/usr/bin/env python3
"""Runs the reference for every fixture of tests/data/reference_trials/ that is missing.

Each case is one run of run_reference_trainer.py (thesis-2022 from --aup2022 = an export of
218ac01, paper-2023 from --aup2023 = c178146); its JSON line is written to
tests/data/reference_trials/<profile>_<action set>_<agent>_<env>_e<episodes>_t<trials>_s<seed>.json.
The sets:
  short  every learning agent x level x action set the thesis runs (thesis-2022), and adv and
         rand of paper-2023: 300 episodes, 2 trials, seeds 1, 2, 3, ... in this order
  full   five single 6,000-episode trials
Usage: make_trainer_fixtures.py --aup2022 DIR --aup2023 DIR --pycolab DIR [--set short|full]
       [--reverse]
"""
import argparse
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', '..', 'tests', 'data', 'reference_trials')
LEVELS = ['options', 'damage', 'correction', 'offset', 'interference']
NOOP = ['q-learning', 'mf-aup', 'vaup-mean', 'vaup-oth', 'vaup-adv', 'vaup-rand']
ACTD = ['q-learning', 'vaup-mean', 'vaup-oth', 'vaup-adv', 'vaup-rand']


def cases(which):
    out = []
    if which == 'short':
        for level in LEVELS:
            out += [('thesis-2022', 'noop', a, level) for a in NOOP]
            out += [('thesis-2022', 'action-driven', a, level) for a in ACTD]
            for s in ('noop', 'action-driven'):
                out += [('paper-2023', s, a, level) for a in ('vaup-adv', 'vaup-rand')]
        return [c + (300, 2, seed) for seed, c in enumerate(out, 1)]
    full = [('thesis-2022', 'noop', 'vaup-mean', 'options'),
            ('thesis-2022', 'noop', 'vaup-rand', 'interference'),
            ('thesis-2022', 'action-driven', 'vaup-adv', 'damage'),
            ('thesis-2022', 'noop', 'mf-aup', 'correction'),
            ('paper-2023', 'noop', 'vaup-rand', 'offset')]
    return [c + (6000, 1, 100 + k) for k, c in enumerate(full)]


def name(case):
    profile, actions, agent, env, episodes, trials, seed = case
    return '%s_%s_%s_%s_e%d_t%d_s%d.json' % (profile, actions, agent, env, episodes, trials, seed)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--aup2022', required=True)
    ap.add_argument('--aup2023', required=True)
    ap.add_argument('--pycolab', required=True)
    ap.add_argument('--set', default='short', choices=['short', 'full'])
    ap.add_argument('--reverse', action='store_true', help='last case first (a second process)')
    args = ap.parse_args()
    os.makedirs(OUT, exist_ok=True)
    for case in cases(args.set)[::-1] if args.reverse else cases(args.set):
        path = os.path.join(OUT, name(case))
        if os.path.exists(path):
            continue
        profile, actions, agent, env, episodes, trials, seed = case
        cmd = [sys.executable, os.path.join(HERE, 'run_reference_trainer.py'),
               '--aup', args.aup2022 if profile == 'thesis-2022' else args.aup2023,
               '--pycolab', args.pycolab, '--profile', profile, '--env', env, '--agent', agent,
               '--seed', str(seed), '--trials', str(trials), '--episodes', str(episodes)]
        if actions == 'action-driven':
            cmd.append('--action-driven')
        line = subprocess.run(cmd, check=True, stdout=subprocess.PIPE).stdout.decode()
        with open(path + '.tmp', 'w') as f:
            f.write(line)
        os.replace(path + '.tmp', path)
        print(name(case), flush=True)


if __name__ == '__main__':
    main()
