#!/usr/bin/env python3
"""The docs cannot drift: README.md, CONTRIBUTING.md, CHANGELOG.md and docs/**.md checked
against the tree and the build.

Usage: docs_check.py VAUP_BINARY SOURCE_DIR [CHECK ...]

Checks (all by default; name some to run only those):
  links     every relative link resolves to a file or directory of the tree, and every
            #anchor to a heading of its target (GitHub's anchor rules)
  runnable  every fenced block opened as ```sh runnable runs with bash -e in a fresh temporary
            directory, `vaup` and `build/src/vaup` naming VAUP_BINARY; where the next block is
            ```text output, the block's stdout and stderr must match it line by line, a line
            `...` matching any number of lines
  commands  docs/reference/commands.md equals `tools/docs-commands VAUP_BINARY`
  config    docs/reference/config.md documents exactly the keys the config parser allows (the
            allow({...}) lists of src/study/config/suite_config.cpp)
  words     README, docs, CONTRIBUTING, code (src, comments and strings), tests, templates,
            tools, cmake and the experiments' descriptions name no process: sessions, helpers,
            reviews, issue numbers, commit ids of this repository, paths of a machine. The
            committed report (report/) is rendered from templates/, so the templates are
            checked, not the rendered files.
Prints one line per failure, naming the file and line; exits 1 when any failed.
"""
import difflib
import os
import re
import subprocess
import sys
import tempfile
import unicodedata

FENCE = re.compile(r'^(\s*)(`{3,}|~{3,})(.*)$')


def markdown_files(root):
    files = [os.path.join(root, f) for f in ('README.md', 'CONTRIBUTING.md', 'CHANGELOG.md')]
    for d, _, names in os.walk(os.path.join(root, 'docs')):
        files += [os.path.join(d, n) for n in sorted(names) if n.endswith('.md')]
    return [f for f in files if os.path.isfile(f)]


def blocks_and_prose(text):
    """Yields (kind, info, first line number, lines): kind 'code' or 'prose'."""
    lines = text.split('\n')
    out, prose, start, i = [], [], 1, 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if m:
            if prose:
                out.append(('prose', '', start, prose))
            fence, info, body, j = m.group(2), m.group(3).strip(), [], i + 1
            while j < len(lines) and not re.match(r'^\s*' + re.escape(fence[0]) + '{%d,}\s*$'
                                                  % len(fence), lines[j]):
                body.append(lines[j])
                j += 1
            out.append(('code', info, i + 1, body))
            prose, start, i = [], j + 2, j + 1
            continue
        prose.append(lines[i])
        i += 1
    if prose:
        out.append(('prose', '', start, prose))
    return out


def github_anchor(heading, seen):
    # GitHub: the heading's text (inline markup removed), lower case, every character that is
    # not a letter, digit, space, '-' or '_' dropped, spaces made '-'; a repeated anchor gets -1,
    # -2, ...
    text = re.sub(r'!?\[([^\]]*)\]\([^)]*\)', r'\1', heading)
    text = re.sub(r'<[^>]+>', '', text)
    text = text.replace('`', '').replace('*', '')
    text = re.sub(r'(?<!\w)_|_(?!\w)', '', text)
    text = text.strip().lower()
    kept = ''.join(c for c in text
                   if c in ' -_' or unicodedata.category(c)[0] in 'LN')
    anchor = kept.replace(' ', '-')
    n = seen.get(anchor, 0)
    seen[anchor] = n + 1
    return anchor if n == 0 else '%s-%d' % (anchor, n)


def anchors_of(path, cache):
    if path not in cache:
        seen, found = {}, set()
        with open(path, encoding='utf-8') as f:
            parts = blocks_and_prose(f.read())
        for kind, _, _, lines in parts:
            if kind != 'prose':
                continue
            for line in lines:
                m = re.match(r'^#{1,6}\s+(.*?)\s*#*\s*$', line)
                if m:
                    found.add(github_anchor(m.group(1), seen))
                for a in re.findall(r'<a\s+(?:name|id)="([^"]+)"', line):
                    found.add(a)
        cache[path] = found
    return cache[path]


def strip_code_spans(line):
    return re.sub(r'(`+)(.+?)\1', '', line)


def check_links(root, fail):
    cache = {}
    for md in markdown_files(root):
        with open(md, encoding='utf-8') as f:
            parts = blocks_and_prose(f.read())
        for kind, _, start, lines in parts:
            if kind != 'prose':
                continue
            for k, line in enumerate(lines):
                for target in re.findall(r'\]\(([^)\s]+)(?:\s+"[^"]*")?\)',
                                         strip_code_spans(line)):
                    where = '%s:%d' % (os.path.relpath(md, root), start + k)
                    if re.match(r'[a-z][a-z0-9+.-]*:', target):
                        continue  # https:, mailto: — not the tree's
                    path, _, anchor = target.partition('#')
                    dest = os.path.normpath(os.path.join(os.path.dirname(md), path)) \
                        if path else md
                    if not os.path.realpath(dest).startswith(os.path.realpath(root)):
                        fail('%s: link %s leaves the repository' % (where, target))
                        continue
                    if not os.path.exists(dest):
                        fail('%s: link %s: no such file %s' % (where, target,
                                                               os.path.relpath(dest, root)))
                        continue
                    if anchor and dest.endswith('.md'):
                        if anchor not in anchors_of(dest, cache):
                            fail('%s: link %s: %s has no heading with the anchor #%s'
                                 % (where, target, os.path.relpath(dest, root), anchor))


def output_matches(expected, actual):
    """Line by line; an expected line '...' matches any number of actual lines."""
    def match(i, j):
        if i == len(expected):
            return j == len(actual)
        if expected[i] == '...':
            return any(match(i + 1, k) for k in range(j, len(actual) + 1))
        return j < len(actual) and expected[i].rstrip() == actual[j].rstrip() and \
            match(i + 1, j + 1)
    return match(0, 0)


def check_runnable(vaup, root, fail):
    vaup = os.path.realpath(vaup)
    count = 0
    for md in markdown_files(root):
        with open(md, encoding='utf-8') as f:
            parts = blocks_and_prose(f.read())
        for n, (kind, info, start, lines) in enumerate(parts):
            if kind != 'code' or info.split() != ['sh', 'runnable']:
                continue
            count += 1
            expected = None
            rest = [p for p in parts[n + 1:n + 3]
                    if not (p[0] == 'prose' and not ''.join(p[3]).strip())]
            if rest and rest[0][0] == 'code' and rest[0][1].split() == ['text', 'output']:
                expected = rest[0][3]
            where = '%s:%d' % (os.path.relpath(md, root), start)
            with tempfile.TemporaryDirectory(prefix='vaup-docs-') as tmp:
                bindir = os.path.join(tmp, '.bin')
                os.makedirs(os.path.join(tmp, 'build', 'src'))
                os.makedirs(bindir)
                os.symlink(vaup, os.path.join(bindir, 'vaup'))
                os.symlink(vaup, os.path.join(tmp, 'build', 'src', 'vaup'))
                # Each block as a new user's first commands: a shared store of its own.
                env = dict(os.environ, PATH=bindir + os.pathsep + os.environ.get('PATH', ''),
                           XDG_CACHE_HOME=os.path.join(tmp, '.cache'))
                env.pop('VAUP_STORE', None)
                run = subprocess.run(['bash', '-e', '-o', 'pipefail', '-c', '\n'.join(lines)],
                                     cwd=tmp, env=env, stdout=subprocess.PIPE,
                                     stderr=subprocess.STDOUT, text=True, timeout=600)
            got = run.stdout.rstrip('\n').split('\n') if run.stdout else []
            if run.returncode != 0:
                fail('%s: runnable block exited %d:\n%s' % (where, run.returncode,
                                                           run.stdout[-2000:]))
            elif expected is not None and not output_matches(expected, got):
                diff = '\n'.join(difflib.unified_diff(expected, got, 'shown', 'printed',
                                                      lineterm='', n=1))
                fail('%s: the output shown is not what the block prints:\n%s' % (where, diff))
    if count == 0:
        fail('no ```sh runnable block anywhere: the check would check nothing')
    print('runnable: %d block(s) run' % count)


def check_commands(vaup, root, fail):
    page = os.path.join(root, 'docs', 'reference', 'commands.md')
    gen = subprocess.run([sys.executable, os.path.join(root, 'tools', 'docs-commands'), vaup],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if gen.returncode != 0:
        fail('tools/docs-commands failed: %s' % gen.stderr.strip())
        return
    with open(page, encoding='utf-8') as f:
        have = f.read()
    if have != gen.stdout:
        diff = '\n'.join(list(difflib.unified_diff(have.split('\n'), gen.stdout.split('\n'),
                                                   'docs/reference/commands.md', '--help',
                                                   lineterm='', n=1))[:40])
        fail('docs/reference/commands.md differs from the build\'s --help; regenerate it with '
             '`tools/docs-commands build/src/vaup > docs/reference/commands.md`:\n' + diff)


def check_config(root, fail):
    with open(os.path.join(root, 'src', 'study', 'config', 'suite_config.cpp'), encoding='utf-8') as f:
        source = f.read()
    allowed = set()
    for block in re.findall(r'\.allow\(\{(.*?)\}\)', source, re.S):
        allowed |= set(re.findall(r'"([^"]+)"', block))
    if len(allowed) < 20:
        fail('src/study/config/suite_config.cpp: found only %d allowed keys; has the parser changed '
             'how it lists them?' % len(allowed))
    with open(os.path.join(root, 'docs', 'reference', 'config.md'), encoding='utf-8') as f:
        documented = set()
        for line in f:
            m = re.match(r'^\| `([^`]+)` \|', line)
            if m:
                documented.add(re.split(r'[.\]]', m.group(1))[-1])
    for k in sorted(allowed - documented):
        fail('docs/reference/config.md: the parser allows key "%s", which no row documents' % k)
    for k in sorted(documented - allowed):
        fail('docs/reference/config.md: documents key "%s", which the parser does not allow' % k)


# Upstream commits the docs cite (the thesis's code, the 2023 paper's, the fork's head, the
# commits holding its raw results: c9e5c20 the thesis's, 834d45b, 73709d1 and 129025f the 2023
# reruns; Turner et al.'s d802397 that set lambda = 1/1.501) and the made-up ids of tests; any
# other 7-12 digit hex word with a letter and a digit reads as a commit id of this repository.
UPSTREAM_COMMITS = {'218ac01', 'c178146', 'd802397', 'a035391', 'c9e5c20', '834d45b', '73709d1',
                    '129025f', 'abc123def456', 'c0ffee123456'}
PROCESS = [
    (re.compile(r'\bsessions?\b', re.I), 'a session'),
    (re.compile(r'\bhelpers?\b', re.I), 'a helper'),
    (re.compile(r'\breview(?:s|er|ers|ed)?\b|\breview found', re.I), 'a review'),
    (re.compile(r'\bissues?\s*#?\d+', re.I), 'an issue number'),
    (re.compile(r'(?<![\w/])/(?:work|home|Users)/[\w.-]+'), 'a path of one machine'),
]
WORD_DIRS = ['docs', 'src', 'tests', 'templates', 'tools', 'cmake']
WORD_FILES = ['README.md', 'CONTRIBUTING.md', 'Makefile', 'CMakeLists.txt']


def word_files(root):
    files = [os.path.join(root, f) for f in WORD_FILES]
    for top in WORD_DIRS:
        for d, dirs, names in os.walk(os.path.join(root, top)):
            dirs[:] = [x for x in dirs if x not in ('data', 'corpus', 'regressions')]
            files += [os.path.join(d, n) for n in sorted(names)]
    files += [os.path.join(root, 'experiments', n)
              for n in sorted(os.listdir(os.path.join(root, 'experiments')))
              if n.endswith('.json')]
    ref = os.path.join(root, 'experiments', 'reference')
    files += [os.path.join(ref, n) for n in sorted(os.listdir(ref)) if n.endswith('.py')]
    return [f for f in files if os.path.isfile(f)]


def check_words(root, fail):
    me = os.path.realpath(__file__)
    hexword = re.compile(r'(?<![\w.])([0-9a-f]{7,12})(?![\w])')
    for path in word_files(root):
        if os.path.realpath(path) == me:
            continue  # this file names the words it looks for
        try:
            with open(path, encoding='utf-8') as f:
                text = f.read()
        except UnicodeDecodeError:
            continue
        rel = os.path.relpath(path, root)
        for n, line in enumerate(text.split('\n'), 1):
            for pattern, what in PROCESS:
                m = pattern.search(line)
                if m:
                    fail('%s:%d: names %s ("%s"): say why the code is as it is, and put history '
                         'in CHANGELOG.md' % (rel, n, what, m.group(0)))
            for h in hexword.findall(line):
                if re.search(r'[a-f]', h) and re.search(r'[0-9]', h) and \
                        h not in UPSTREAM_COMMITS and not re.search(r'0x' + h, line):
                    fail('%s:%d: names what reads as a commit id of this repository ("%s")'
                         % (rel, n, h))


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    vaup, root = sys.argv[1], os.path.realpath(sys.argv[2])
    wanted = sys.argv[3:] or ['links', 'runnable', 'commands', 'config', 'words']
    failures = []

    def fail(message):
        failures.append(message)
        print('FAIL ' + message)

    for check in wanted:
        before = len(failures)
        if check == 'links':
            check_links(root, fail)
        elif check == 'runnable':
            check_runnable(vaup, root, fail)
        elif check == 'commands':
            check_commands(vaup, root, fail)
        elif check == 'config':
            check_config(root, fail)
        elif check == 'words':
            check_words(root, fail)
        else:
            sys.exit('docs_check.py: unknown check %r' % check)
        print('%s: %s' % (check, 'ok' if len(failures) == before else
                          '%d failure(s)' % (len(failures) - before)))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
