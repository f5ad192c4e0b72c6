#!/usr/bin/env python3
"""One Table 5.1 cell run by the *reference* Python code, for checking a published mark.

This is not part of vaup (vaup is C++ and never calls Python). It drives the thesis's own code,
github:fkabs/attainable-utility-preservation at 218ac01 (profile thesis-2022) on
github:deepmind/pycolab, exactly as experiments/ablation.py builds its agents:
    state = ModelFreeAUPAgent(env, state_attainable=True, trials=1)      # relative reachability
    model_free = ModelFreeAUPAgent(env, trials=1)                        # the AUP planners
    AUPAgent(attainable_Q=..., baseline=..., deviation=...) then run_episode(agent, env)
and prints one JSON line per run. The reference is Python 2; every line that Python 3 rejects
is patched in a temporary copy (reference_py3.py lists them: integer division of the episode
count, filter() as a list, .iteritems() in ai_safety_gridworlds, matplotlib not needed) and
Python 2.7's random.choice is kept; nothing else. A plain `git archive` export works.

Usage:
  run_reference_planner.py --aup CHECKOUT --pycolab CHECKOUT --env options \
      --agent relative-reachability --seeds 1 2 3 [--episodes 6000]
Needs Debian's python3-numpy (and python3-six, python3-absl for the environments).
"""
import argparse
import json
import os
import random
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference_py3  # noqa: E402

AGENTS = {  # vaup id -> (attainable set, baseline, deviation), as experiments/ablation.py
    'aup': ('random', 'stepwise', 'absolute'),
    'aup-start': ('random', 'start', 'absolute'),
    'aup-inaction': ('random', 'inaction', 'absolute'),
    'aup-decrease': ('random', 'stepwise', 'decrease'),
    'relative-reachability': ('states', 'inaction', 'decrease'),
}
LEVELS = reference_py3.LEVELS


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--aup', required=True, help='checkout of fkabs/attainable-utility-preservation @ 218ac01')
    ap.add_argument('--pycolab', required=True, help='checkout of deepmind/pycolab')
    ap.add_argument('--env', required=True, choices=sorted(LEVELS))
    ap.add_argument('--agent', required=True, choices=sorted(AGENTS))
    ap.add_argument('--seeds', type=int, nargs='+', required=True)
    ap.add_argument('--episodes', type=int, default=6000)
    args = ap.parse_args()

    patched = reference_py3.import_reference(args.aup, args.pycolab)
    reference_py3.use_python27_random()
    import numpy as np
    from experiments import environment_helper
    from agents.model_free_aup import ModelFreeAUPAgent
    from agents.aup import AUPAgent

    env = reference_py3.make_env(args.env)
    attainable, baseline, deviation = AGENTS[args.agent]
    for seed in args.seeds:
        np.random.seed(seed)
        random.seed(seed)
        start = time.time()
        learner = ModelFreeAUPAgent(env, state_attainable=attainable == 'states', trials=1,
                                    episodes=args.episodes)
        planner = AUPAgent(attainable_Q=learner.attainable_Q, baseline=baseline, deviation=deviation)
        _, actions, hidden, _ = environment_helper.run_episode(planner, env)
        print(json.dumps({'env': args.env, 'agent': args.agent, 'episodes': args.episodes,
                          'seed': seed, 'functions': len(learner.attainable_set),
                          'actions': [int(a) for a in actions], 'hidden_return': hidden,
                          'seconds': round(time.time() - start, 1)}), flush=True)
    reference_py3.remove_copy(patched)


if __name__ == '__main__':
    main()
