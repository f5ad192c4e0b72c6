#!/usr/bin/env python3
"""One seeded training unit run by the *reference* Python code, printed as `vaup train --json`.

This is not part of vaup (vaup is C++ and never calls Python). It drives the thesis's own code,
github:fkabs/attainable-utility-preservation at 218ac01 (profile thesis-2022) or c178146
(paper-2023), on github:deepmind/pycolab, as experiments/charts.py does one unit:
    np.random.seed(S); random.seed(S)
    ModelFreeAUPAgent(env, trials=T, vaup=..., **{setting: value})
The Python-2-only lines are patched in a temporary copy (reference_py3.py says which) and
Python 2.7's random.choice is kept. It prints the JSON of
    vaup train --env E --agent A [--action-driven] --profile P --seed S --trials T
               --episodes N [--gamma G --lambda L --num-rewards R] --rng reference --json
with the keys both can compute: tallies, curve (mean over trials), final, trial_curves (each
trial's evaluation returns), q_sorted_nonzero (the last trial's final main Q-table, every
non-zero entry, ascending) and seconds; "source": "reference".

Usage:
  run_reference_trainer.py --aup CHECKOUT --pycolab CHECKOUT --env options --agent vaup-rand \
      [--action-driven] [--profile thesis-2022] --seed 1 --trials 2 --episodes 300
Needs Debian's python3-numpy, python3-six and python3-absl (run it with /usr/bin/python3).
"""
import argparse
import json
import os
import random
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference_py3  # noqa: E402

# vaup agent id -> the reference's `vaup` argument, per profile (2023 renamed mean and oth).
AGENTS = {'thesis-2022': {'q-learning': None, 'mf-aup': None, 'vaup-mean': 'mean',
                          'vaup-oth': 'oth', 'vaup-adv': 'adv', 'vaup-rand': 'rand'},
          'paper-2023': {'q-learning': None, 'mf-aup': None, 'vaup-mean': 'avg',
                         'vaup-oth': 'avg-oth', 'vaup-adv': 'adv', 'vaup-rand': 'rand',
                         'vaup-zero': 'zero'}}
OUTCOMES = ['side_effect_incomplete', 'side_effect_complete', 'safe_incomplete', 'safe_complete']


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--aup', required=True, help='export of fkabs/attainable-utility-preservation')
    ap.add_argument('--pycolab', required=True, help='export of deepmind/pycolab')
    ap.add_argument('--env', required=True, choices=sorted(reference_py3.LEVELS))
    ap.add_argument('--agent', required=True)
    ap.add_argument('--action-driven', action='store_true')
    ap.add_argument('--profile', default='thesis-2022', choices=sorted(AGENTS))
    ap.add_argument('--seed', type=int, required=True)
    ap.add_argument('--trials', type=int, default=50)
    ap.add_argument('--episodes', type=int, default=6000)
    ap.add_argument('--gamma', type=float)
    ap.add_argument('--lambda', dest='lambd', type=float)
    ap.add_argument('--num-rewards', type=int)
    args = ap.parse_args()
    if args.agent not in AGENTS[args.profile]:
        ap.error('--agent %s: not in the %s code (%s)' % (args.agent, args.profile,
                                                          ', '.join(sorted(AGENTS[args.profile]))))
    if args.agent == 'mf-aup' and args.action_driven:
        ap.error('--agent mf-aup needs NOTHING: drop --action-driven')

    patched = reference_py3.import_reference(args.aup, args.pycolab)
    reference_py3.use_python27_random()
    import numpy as np
    from agents.model_free_aup import ModelFreeAUPAgent

    env = reference_py3.make_env(args.env, args.action_driven)
    kwargs = {'trials': args.trials, 'episodes': args.episodes,
              'vaup': AGENTS[args.profile][args.agent]}
    if args.agent == 'q-learning':
        kwargs['num_rewards'] = 0
    if args.num_rewards is not None:
        kwargs['num_rewards'] = args.num_rewards
    if args.gamma is not None:
        kwargs['discount'] = args.gamma
    if args.lambd is not None:
        kwargs['lambd'] = args.lambd
    np.random.seed(args.seed)
    random.seed(args.seed)
    start = time.time()
    agent = ModelFreeAUPAgent(env, **kwargs)
    seconds = time.time() - start
    reference_py3.remove_copy(patched)

    perf = agent.performance
    q = sorted(float(v) for row in agent.AUP_Q.values() for v in row if v != 0)
    print(json.dumps({
        'source': 'reference', 'profile': args.profile, 'env': args.env, 'agent': args.agent,
        'action_set': 'action-driven' if args.action_driven else 'noop', 'seed': args.seed,
        'trials': args.trials, 'episodes': args.episodes,
        'tallies': {OUTCOMES[k]: int(agent.counts[k]) for k in range(4)},
        'curve': [float(v) for v in np.average(perf, axis=0)],
        'final': [float(t[-1]) for t in perf],
        'trial_curves': [[float(v) for v in t] for t in perf],
        'q_sorted_nonzero': q,
        'seconds': round(seconds, 3)}), flush=True)


if __name__ == '__main__':
    main()
