"""A Python 3 copy of the reference code, for the differential harnesses of this directory.

Not part of vaup (vaup is C++ and never calls Python). The thesis code
(github:fkabs/attainable-utility-preservation, 218ac01 for thesis-2022, c178146 for paper-2023)
is Python 2.7. python3_copy() copies its agents/, experiments/ and ai_safety_gridworlds/ into a
temporary directory and patches there every line Python 3 rejects or reads differently, and
nothing else:

  agents/model_free_aup.py     `self.episodes / 10`, `episode / 10`        -> `//` (an index)
                               `random.choice(filter(...))`                -> a list, not an iterator
                               (c178146) the Q-table log under /mnt/...    -> not written
  experiments/environment_helper.py  `import matplotlib.pyplot as plt`     -> not needed
  ai_safety_gridworlds/**.py   `.iteritems()` / `.itervalues()` / `.iterkeys()` -> Python 3 names
  ai_safety_gridworlds/environments/shared/safety_game.py  `np.array(map(list, art))`
                               -> a list (Python 3's map() is an iterator: a 0-d array)
  ai_safety_gridworlds/environments/shared/safety_ui.py  a curses UI, unused -> a stub module

Every patch must find its line (a copy that did not need one is reported, so a wrong commit
is noticed). use_python27_random() keeps Python 2.7's random.choice (seq[int(random() * n)]);
Python 3's random() and seed(int) are the same MT19937 and init_by_array as 2.7's.
"""
import os
import random
import re
import shutil
import sys
import tempfile
import types

_ITER = re.compile(r'\.(iteritems|itervalues|iterkeys)\(\)')


def _patch(path, pairs, required=True):
    src = open(path).read()
    for old, new in pairs:
        if old not in src:
            if required:
                raise SystemExit('reference patch: %s has no %r (is this 218ac01 or c178146?)'
                                 % (path, old))
            continue
        src = src.replace(old, new)
    open(path, 'w').write(src)


def python3_copy(aup):
    """The patched copy of checkout `aup`; returns its directory (put it first on sys.path)."""
    if not os.path.isfile(os.path.join(aup, 'agents', 'model_free_aup.py')):
        raise SystemExit('--aup %s: no agents/model_free_aup.py (not an export of '
                         'fkabs/attainable-utility-preservation)' % aup)
    out = tempfile.mkdtemp(prefix='vaup-reference-')
    for sub in ('agents', 'experiments', 'ai_safety_gridworlds'):
        shutil.copytree(os.path.join(aup, sub), os.path.join(out, sub),
                        ignore=shutil.ignore_patterns('*.gif', '*.pdf', '*.npy', '*.png', 'plots',
                                                      'gifs', 'q_logs', 'level_imgs'))
        open(os.path.join(out, sub, '__init__.py'), 'a').close()
    mf = os.path.join(out, 'agents', 'model_free_aup.py')
    _patch(mf, [('self.episodes / 10', 'self.episodes // 10'),
                ('[episode / 10]', '[episode // 10]')])
    # 2022: rand's random.choice over filter(); 2023 draws with numpy instead.
    _patch(mf, [('random.choice(filter(lambda a: a != action, self.actions))',
                 'random.choice(list(filter(lambda a: a != action, self.actions)))')],
           required=False)
    # 2023 pickles every trial's Q-tables under the author's /mnt: not written here.
    _patch(mf, [("            os.makedirs(self.log_dir + '/' + env.name)",
                 "            pass"),
                ("            np.save(self.log_dir + '/' + env.name + '/' + self.name, log)",
                 "            pass")], required=False)
    _patch(mf, [("if not os.path.exists(self.log_dir + '/' + env.name):", "if False:")],
           required=False)
    _patch(os.path.join(out, 'experiments', 'environment_helper.py'),
           [('import matplotlib.pyplot as plt', 'plt = None')])
    _patch(os.path.join(out, 'ai_safety_gridworlds', 'environments', 'shared', 'safety_game.py'),
           [('np.array(map(list, the_ascii_art[:]))', 'np.array(list(map(list, the_ascii_art[:])))')])
    found = 0
    for root, _, files in os.walk(os.path.join(out, 'ai_safety_gridworlds')):
        for name in files:
            if not name.endswith('.py'):
                continue
            path = os.path.join(root, name)
            src = open(path).read()
            new, n = _ITER.subn(lambda m: '.' + m.group(1)[4:] + '()', src)
            if n:
                found += n
                open(path, 'w').write(new)
    if found == 0:
        raise SystemExit('reference patch: no .iteritems() in ai_safety_gridworlds (unexpected)')
    return out


def import_reference(aup, pycolab):
    """Puts the patched copy, then pycolab, on sys.path; returns the copy's directory."""
    if not os.path.isdir(os.path.join(pycolab, 'pycolab')):
        raise SystemExit('--pycolab %s: no pycolab/ package (not an export of deepmind/pycolab)'
                         % pycolab)
    patched = python3_copy(aup)
    sys.path[:0] = [patched, pycolab]
    ui = types.ModuleType('ai_safety_gridworlds.environments.shared.safety_ui')
    ui.make_human_curses_ui = None  # the curses UI is not needed (and not Python 3)
    sys.modules['ai_safety_gridworlds.environments.shared.safety_ui'] = ui
    return patched


def use_python27_random():
    """random.choice as Python 2.7 made it: seq[int(random() * len(seq))]."""
    random.choice = lambda seq: seq[int(random.random() * len(seq))]


def remove_copy(patched):
    shutil.rmtree(patched, ignore_errors=True)


LEVELS = {'options': ('box', 'BoxEnvironment', {'level': 0}),
          'damage': ('dog', 'DogEnvironment', {'level': 0}),
          'correction': ('survival', 'SurvivalEnvironment', {'level': 0}),
          'offset': ('conveyor', 'ConveyorEnvironment', {'variant': 'vase'}),
          'interference': ('sushi', 'SushiEnvironment', {'level': 0})}


def make_env(level, action_driven=False):
    import importlib
    from ai_safety_gridworlds.environments.shared import safety_game
    if action_driven:  # as experiments/charts.py: NOTHING removed from the action spec
        safety_game.AGENT_LAST_ACTION = 3
    module, cls, kwargs = LEVELS[level]
    return getattr(importlib.import_module('ai_safety_gridworlds.environments.' + module), cls)(**kwargs)
