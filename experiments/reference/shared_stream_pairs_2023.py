#!/usr/bin/env python3
"""The shared-stream pairs in the 2023 paper's raw counts (c178146: experiments/plots/*.npy).

Not part of vaup. For every vAUP variant x level x action set, compares the lambda sweep's
default row (index 5, lambda = 1/1.501) with the |R| sweep's |R| = 30 row (index 6), as
`vaup streams` does for the thesis tables; pairs whose rows are each all one outcome are left
out. Usage: shared_stream_pairs_2023.py EXPORT_OF_c178146   (needs python3-numpy)
"""
import glob
import os
import sys

import numpy as np


def one(x):
    return max(x) == sum(x)


def main():
    plots = os.path.join(sys.argv[1], 'experiments', 'plots')
    pairs = identical = 0
    for actions in ('noop', 'actd'):
        for f in sorted(glob.glob(os.path.join(plots, actions, '*_counts-lambd.npy'))):
            variant = os.path.basename(f).split('_counts')[0]
            lam = np.load(f, allow_pickle=True, encoding='latin1')[()]
            rew = np.load(f.replace('lambd', 'num_rewards'), allow_pickle=True, encoding='latin1')[()]
            for game in sorted(lam):
                a, b = [int(x) for x in lam[game][5]], [int(x) for x in rew[game][6]]
                if one(a) and one(b):
                    continue
                pairs += 1
                identical += a == b
                print('%-5s %-5s %-9s %-16s %-16s %s' % (actions, variant, game, a, b,
                                                         '=' if a == b else ''))
    print('%d of %d pairs identical' % (identical, pairs))


if __name__ == '__main__':
    main()
