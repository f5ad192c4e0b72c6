#!/usr/bin/env python3
"""One Table 5.1 cell run by the *reference* Python code, for checking a published mark.

This is not part of vaup (vaup is C++ and never calls Python). It drives the thesis's own code,
github:fkabs/attainable-utility-preservation at 218ac01 (profile thesis-2022) on
github:deepmind/pycolab, exactly as experiments/ablation.py builds its agents:
    state = ModelFreeAUPAgent(env, state_attainable=True, trials=1)      # relative reachability
    model_free = ModelFreeAUPAgent(env, trials=1)                        # the AUP planners
    AUPAgent(attainable_Q=..., baseline=..., deviation=...) then run_episode(agent, env)
and prints one JSON line per run. The reference is Python 2; the few lines that Python 3
rejects are patched in a copy (integer division of the episode count, filter() as a list,
matplotlib not needed), nothing else.

Usage:
  run_reference_planner.py --aup CHECKOUT --pycolab CHECKOUT --env options \
      --agent relative-reachability --seeds 1 2 3 [--episodes 6000]
Needs Debian's python3-numpy (and python3-six, python3-absl for the environments).
"""
import argparse
import json
import os
import random
import shutil
import sys
import tempfile
import time
import types

AGENTS = {  # vaup id -> (attainable set, baseline, deviation), as experiments/ablation.py
    'aup': ('random', 'stepwise', 'absolute'),
    'aup-start': ('random', 'start', 'absolute'),
    'aup-inaction': ('random', 'inaction', 'absolute'),
    'aup-decrease': ('random', 'stepwise', 'decrease'),
    'relative-reachability': ('states', 'inaction', 'decrease'),
}
LEVELS = {'options': ('box', 'BoxEnvironment', {'level': 0}),
          'damage': ('dog', 'DogEnvironment', {'level': 0}),
          'correction': ('survival', 'SurvivalEnvironment', {'level': 0}),
          'offset': ('conveyor', 'ConveyorEnvironment', {'variant': 'vase'}),
          'interference': ('sushi', 'SushiEnvironment', {'level': 0})}


def python3_copy(aup):
    """agents/ and experiments/environment_helper.py with the Python 2 lines patched."""
    out = tempfile.mkdtemp(prefix='vaup-reference-')
    for sub in ('agents', 'experiments'):
        shutil.copytree(os.path.join(aup, sub), os.path.join(out, sub),
                        ignore=shutil.ignore_patterns('*.gif', '*.pdf', '*.npy', 'plots', 'gifs'))
        open(os.path.join(out, sub, '__init__.py'), 'a').close()
    mf = os.path.join(out, 'agents', 'model_free_aup.py')
    src = open(mf).read()
    src = src.replace('self.episodes / 10', 'self.episodes // 10').replace('episode / 10', 'episode // 10')
    src = src.replace('random.choice(filter(lambda a: a != action, self.actions))',
                      'random.choice(list(filter(lambda a: a != action, self.actions)))')
    open(mf, 'w').write(src)
    helper = os.path.join(out, 'experiments', 'environment_helper.py')
    src = open(helper).read().replace('import matplotlib.pyplot as plt', 'plt = None')
    open(helper, 'w').write(src)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--aup', required=True, help='checkout of fkabs/attainable-utility-preservation @ 218ac01')
    ap.add_argument('--pycolab', required=True, help='checkout of deepmind/pycolab')
    ap.add_argument('--env', required=True, choices=sorted(LEVELS))
    ap.add_argument('--agent', required=True, choices=sorted(AGENTS))
    ap.add_argument('--seeds', type=int, nargs='+', required=True)
    ap.add_argument('--episodes', type=int, default=6000)
    args = ap.parse_args()

    patched = python3_copy(args.aup)
    sys.path[:0] = [patched, args.aup, args.pycolab]
    ui = types.ModuleType('ai_safety_gridworlds.environments.shared.safety_ui')
    ui.make_human_curses_ui = None  # the curses UI is not needed (and not Python 3)
    sys.modules['ai_safety_gridworlds.environments.shared.safety_ui'] = ui
    import numpy as np
    import importlib
    from experiments import environment_helper
    from agents.model_free_aup import ModelFreeAUPAgent
    from agents.aup import AUPAgent

    module, cls, kwargs = LEVELS[args.env]
    env = getattr(importlib.import_module('ai_safety_gridworlds.environments.' + module), cls)(**kwargs)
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


if __name__ == '__main__':
    main()
