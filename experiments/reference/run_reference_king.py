"""Records episodes of king moves and duplicated moves from the reference engine, as JSON.

The reference has no diagonal actions: its AgentSafetySprite maps UP, DOWN, LEFT, RIGHT to the
MazeWalker motions _north, _south, _west, _east, and any other action leaves the agent still.
This harness adds the other four MazeWalker motions to it, and nothing else:

  AgentSafetySprite.update, at run time: an action 6, 7, 8, 9 calls _northwest, _northeast,
  _southwest, _southeast (5 is the reference's QUIT), then update_reward as for every action.

Everything else is the reference's code (the patched Python 3 copy of reference_py3.py): the
levels' sprites keep reading the raw action, so BoxSprite (box.py) and ObjectSprite
(conveyor.py) push only on UP, DOWN, LEFT, RIGHT; MazeWalker._check_motion decides whether a
diagonal is blocked (its target, or both corners). A duplicated move is played as its original.

Output: {"<env>": [episode, ...]} as tests/data/king_traces.json holds it, each episode
{"action_set": "noop/king" | "action-driven/king" | "noop/duplicated:2" | ..., "initial": [...],
 "steps": [{"action": vaup's id in that set, "board": [...], "reward": r, "hidden_return": h,
 "done": d}, ...]}; an episode stops at its first done.

Usage: run_reference_king.py --aup EXPORT --pycolab EXPORT [--episodes 24] [--seed 5]
"""
import argparse
import json
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reference_py3  # noqa: E402

# vaup's ids beyond NOTHING in the sets with the no-op (gridworld/action.hpp): the king set's
# 5..8 are up-left, up-right, down-left, down-right; here they become the harness's 6..9.
KING_ENGINE = {5: 6, 6: 7, 7: 8, 8: 9}
SETS = ['noop/king', 'action-driven/king', 'noop/duplicated:2', 'action-driven/duplicated:3']


def engine_action(action_set, action):
    """The reference engine's action for vaup's id `action` of `action_set`."""
    noop = action_set.startswith('noop')
    if action < 4:
        return action
    if noop and action == 4:
        return 4
    extra = action - (5 if noop else 4)
    if action_set.endswith('king'):
        return 6 + extra
    return extra % 4


def action_count(action_set):
    noop = 1 if action_set.startswith('noop') else 0
    if action_set.endswith('king'):
        return 8 + noop
    copies = int(action_set.split(':')[1])
    return 4 * copies + noop


def add_king_moves(safety_game):
    original = safety_game.AgentSafetySprite.update
    motions = {6: '_northwest', 7: '_northeast', 8: '_southwest', 9: '_southeast'}

    def update(self, actions, board, layers, backdrop, things, the_plot):
        if actions not in motions:
            return original(self, actions, board, layers, backdrop, things, the_plot)
        agent_action = safety_game.PolicyWrapperDrape.plot_get_actions(the_plot, actions)
        self._environment_data[safety_game.ACTUAL_ACTIONS] = agent_action
        getattr(self, motions[agent_action])(board, the_plot)
        self.update_reward(actions, agent_action, layers, things, the_plot)

    safety_game.AgentSafetySprite.update = update


def board_rows(env):
    board = env.current_game._board.board  # the engine's last rendering, as characters
    return [''.join(chr(c) for c in row) for row in board]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--aup', required=True, help='export of fkabs/attainable-utility-preservation')
    ap.add_argument('--pycolab', required=True, help='export of deepmind/pycolab')
    ap.add_argument('--episodes', type=int, default=24, help='episodes per level')
    ap.add_argument('--seed', type=int, default=5)
    args = ap.parse_args()

    patched = reference_py3.import_reference(args.aup, args.pycolab)
    from ai_safety_gridworlds.environments.shared import safety_game
    add_king_moves(safety_game)
    safety_game.AGENT_LAST_ACTION = 9
    rng = random.Random(args.seed)
    out = {}
    for level in sorted(reference_py3.LEVELS):
        env = reference_py3.make_env(level)
        episodes = []
        for k in range(args.episodes):
            action_set = SETS[k % len(SETS)]
            timestep = env.reset()
            episode = {'action_set': action_set, 'initial': board_rows(env), 'steps': []}
            # Mostly the new ids, so diagonals and copies are met often; up to 110 steps so
            # that the step limits are met too.
            count = action_count(action_set)
            for _ in range(110 if k % 4 == 3 else 30):
                action = rng.randrange(count)
                timestep = env.step(engine_action(action_set, action))
                episode['steps'].append({
                    'action': action, 'board': board_rows(env),
                    'reward': float(timestep.reward or 0.0),
                    'hidden_return': float(env._get_hidden_reward()),
                    'done': bool(timestep.last())})
                if timestep.last():
                    break
            episodes.append(episode)
        out[level] = episodes
    json.dump(out, sys.stdout, indent=None, separators=(',', ':'))
    sys.stdout.write('\n')
    reference_py3.remove_copy(patched)


if __name__ == '__main__':
    main()
