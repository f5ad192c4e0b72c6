#!/usr/bin/python3
"""`vaup verify --raw` on the committed dataset (report/data, no unit store): the shipped raw
results give the known transcription (135 of 135 tally tables, 269 of 270 performance cells,
Table A.141's Interference 25% quantile named); a copy with one count moved between two columns
names that cell; a copy with a mistyped count, and a file not there, are one-line errors naming
the file and the key, exit 2. Without per-trial curves every curve is "not judged".

Usage: verify_raw_test.py VAUP SOURCE_DIR
"""
import json
import os
import subprocess
import sys
import tempfile

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print('FAIL ' + what)


def verify(vaup, root, data, *args):
    p = subprocess.run([vaup, 'verify', '--data', data, '--results', os.path.join(data, 'none'),
                        *args], cwd=root, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def main():
    vaup, root = sys.argv[1], sys.argv[2]
    data = os.path.join(root, 'report', 'data')
    shipped = os.path.join(root, 'experiments', 'published', 'raw', 'thesis-2022.json')

    rc, out, err = verify(vaup, root, data)
    check(rc == 0, 'shipped raw results: exit 0 (%d: %s)' % (rc, err.strip()))
    check('tally tables equal to the raw counts: 135 of 135' in out, 'shipped: 135 of 135 tables')
    check('the raw trials\' averaged statistics (within 0.005): 269 of 270' in out,
          'shipped: 269 of 270 performance cells')
    check('differs: A.141 interference q25: printed 8, raw 0.8' in out, 'shipped: A.141 named')
    check('0 differ, 0 equivalent, 0 inconclusive, 45 not judged' in out,
          'shipped: without curves the 45 thesis curves are not judged')

    with open(shipped) as f:
        doc = json.load(f)
    # Model-free AUP, no-op, Options, gamma (Table A.1), the code's row 3 (gamma = 0.984375):
    # one trial moved from safe/complete to safe/incomplete, the sum kept.
    block = next(c for c in doc['counts'] if (c['agent'], c['action_set'], c['env'],
                                             c['param']) == ('mf-aup', 'noop', 'options', 'gamma'))
    row = block['rows'][3]
    check(row[3] > 0, 'the planted row has a safe/complete trial to move')
    row[3] -= 1
    row[2] += 1
    with tempfile.TemporaryDirectory() as tmp:
        planted = os.path.join(tmp, 'thesis-2022.json')
        with open(planted, 'w') as f:
            json.dump(doc, f)
        rc, out, err = verify(vaup, root, data, '--raw', planted)
        check(rc == 0, 'planted: exit 0 (%d: %s)' % (rc, err.strip()))
        check('tally tables equal to the raw counts: 134 of 135' in out, 'planted: 134 of 135')
        check('differs: A.1 0.984 safe_incomplete: printed 0, raw 1' in out,
              'planted: the safe_incomplete cell named')
        check('differs: A.1 0.984 safe_complete: printed %d, raw %d' % (row[3] + 1, row[3]) in out,
              'planted: the safe_complete cell named')
        check('raw results %s not found' % os.path.join(tmp, 'paper-2023.json') in out,
              'planted: the absent 2023 file is a note')

        block['rows'][3][0] = 'one'
        with open(planted, 'w') as f:
            json.dump(doc, f)
        rc, out, err = verify(vaup, root, data, '--raw', planted)
        check(rc == 2, 'mistyped: exit 2 (%d)' % rc)
        check(err.strip() == 'vaup: error: %s: counts[0].rows[3][0]: expected an integer' %
              planted, 'mistyped: one line naming file and key (%s)' % err.strip())

        rc, out, err = verify(vaup, root, data, '--raw', os.path.join(tmp, 'none.json'))
        check(rc == 2, 'absent: exit 2 (%d)' % rc)
        check(err.strip() == 'vaup: error: %s: cannot be read: No such file or directory' %
              os.path.join(tmp, 'none.json'), 'absent: the OS\'s reason (%s)' % err.strip())

    print('%d failure(s)' % len(failures))
    sys.exit(1 if failures else 0)


if __name__ == '__main__':
    main()
